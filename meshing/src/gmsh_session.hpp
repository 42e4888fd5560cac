#pragma once
// One gmsh API session: initialise with the command-line style arguments (-setnumber), keep gmsh
// quiet but log its messages, finalise on destruction. gmsh is a process-wide singleton: one session
// at a time. Known gmsh 4.8 behaviour this works around:
//  - errors are thrown as std::string; getLastError() keeps its value across sessions, so errors are
//    taken from this session's log instead;
//  - an error while meshing is thrown inside OpenMP regions and aborts the process: meshing runs with
//    General.AbortOnError = 0 and the log is checked afterwards;
//  - after a .geo syntax error the parser stays broken for the rest of the process ("line 0: syntax
//    error" on the next file): porosph-mesh handles one model per process.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace porosph::meshing {

class GmshSession {
 public:
  // set_numbers: name/value pairs handed to gmsh as `-setnumber NAME VALUE` (they set DefineConstant[]
  // parameters of a .geo, and gmsh options). verbose: gmsh prints its own messages too.
  explicit GmshSession(const std::vector<std::pair<std::string, double>>& set_numbers = {}, bool verbose = false);
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  // gmsh's last error message in this session ("" if none) and the warnings it logged.
  std::string last_error() const;
  std::vector<std::string> warnings() const;
};

// Runs f; should gmsh crash inside it (gmsh 4.8 dies with SIGSEGV on some inputs, e.g.
// Mesh.Algorithm = 8), prints "porosph-mesh: gmsh crashed while <what>" and exits with `exit_code`
// instead of dumping core. No exception can come back from such a crash, so this is all one can do.
void with_crash_guard(const std::string& what, int exit_code, const std::function<void()>& f);

}  // namespace porosph::meshing
