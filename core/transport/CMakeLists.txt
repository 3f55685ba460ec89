# trajlab_transport: the byte links of core/link/byte_link.h over TCP (Qt Network), serial ports
# (Qt SerialPort) and pseudo-terminals (POSIX), the controller side's listener, and a local
# emulator process. The only place core-side code links Qt; its headers include no Qt.
add_library(trajlab_transport STATIC
  link_address.cpp
  tcp_link.cpp
  serial_link.cpp
  serial_ports.cpp
  pseudo_terminal.cpp
  pty_master_link.cpp
  link_listener.cpp
  link_open.cpp
  local_emulator.cpp
  stream_driver.cpp)
target_link_libraries(trajlab_transport
  PUBLIC trajlab_core
  PRIVATE Qt6::Core Qt6::Network Qt6::SerialPort util trajlab_warnings)
