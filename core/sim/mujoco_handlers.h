#pragma once
// MuJoCo's error and warning hooks. Without them MuJoCo prints "Press Enter to exit", waits on
// stdin and exits the program; with them a MuJoCo error throws trajlab::Error ("MuJoCo: …") out
// of the MuJoCo call that raised it, and a warning is kept as a message.

#include <string>
#include <vector>

namespace trajlab {

// Installs both hooks (once per process; later calls do nothing). SimModel calls it itself; a
// program that calls MuJoCo directly calls it before its first MuJoCo call.
void installMujocoHandlers();

// The warnings MuJoCo has given since the last call (oldest first, each "MuJoCo: …"), removed.
// Thread-safe.
std::vector<std::string> takeMujocoWarnings();

}  // namespace trajlab
