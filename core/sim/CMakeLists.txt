# trajlab_sim: the MuJoCo model of the SCARA and the servo simulation. The only core part that
# links MuJoCo, so that trajlab_core stays MuJoCo-free.
add_library(trajlab_sim STATIC mujoco_handlers.cpp scara_mjcf.cpp servo_simulation.cpp sim_model.cpp
                               simulation_file.cpp executed_simulation.cpp)
target_include_directories(trajlab_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(trajlab_sim PUBLIC trajlab_core mujoco::mujoco
                                  PRIVATE nlohmann_json::nlohmann_json trajlab_warnings)

# The hand-editable template resources/models/scara.xml is compiled in (re-read on every edit).
set(SCARA_TEMPLATE_FILE ${TRAJLAB_RESOURCE_DIR}/models/scara.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SCARA_TEMPLATE_FILE})
file(READ ${SCARA_TEMPLATE_FILE} SCARA_TEMPLATE)
configure_file(scara_template.h.in ${CMAKE_CURRENT_BINARY_DIR}/scara_template.h @ONLY)
