target_sources(trajlab_core PRIVATE checked_output.cpp error.cpp file_io.cpp last_resort.cpp
                                    live_temporaries.cpp memory_policy.cpp message_text.cpp
                                    resource_dir.cpp version.cpp)
# The checkout's path is compiled into this one file only (see resource_dir.h).
set_source_files_properties(resource_dir.cpp TARGET_DIRECTORY trajlab_core PROPERTIES
  COMPILE_DEFINITIONS TRAJLAB_RESOURCE_DIR="${TRAJLAB_RESOURCE_DIR}")
# The version is compiled into this one file only (see version.h).
set_source_files_properties(version.cpp TARGET_DIRECTORY trajlab_core PROPERTIES
  COMPILE_DEFINITIONS TRAJLAB_VERSION="${TrajLab_VERSION}")
