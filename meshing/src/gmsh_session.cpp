#include "gmsh_session.hpp"

#include <gmsh.h>
#include <unistd.h>

#include <cctype>
#include <csignal>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace porosph::meshing {

namespace {
bool g_active = false;

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
}  // namespace

GmshSession::GmshSession(const std::vector<std::pair<std::string, double>>& set_numbers, bool verbose) {
  if (g_active) throw std::logic_error("internal: a gmsh session is already open");
  // gmsh's own parser handles -setnumber exactly as its command line does.
  std::vector<std::string> args{"porosph-mesh"};
  for (const auto& [name, value] : set_numbers) {
    args.push_back("-setnumber");
    args.push_back(name);
    args.push_back(number_text(value));
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  gmsh::initialize(static_cast<int>(args.size()), argv.data(), false);  // no user gmshrc: reproducible
  g_active = true;
  gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
  gmsh::logger::start();
}

GmshSession::~GmshSession() {
  try {
    gmsh::logger::stop();
    gmsh::finalize();
  } catch (...) {
  }
  g_active = false;
}

std::string GmshSession::last_error() const {
  std::vector<std::string> log;
  gmsh::logger::get(log);
  for (auto it = log.rbegin(); it != log.rend(); ++it)
    if (it->rfind("Error: ", 0) == 0) {
      std::string e = it->substr(7);
      while (!e.empty() && std::isspace(static_cast<unsigned char>(e.back()))) e.pop_back();
      return e;
    }
  return "";
}

std::vector<std::string> GmshSession::warnings() const {
  std::vector<std::string> log, out;
  gmsh::logger::get(log);
  for (auto& l : log)
    if (l.rfind("Warning", 0) == 0) out.push_back(l);
  return out;
}

namespace {
char g_crash_message[512];
int g_crash_code = 1;

extern "C" void on_crash(int) {
  // Only async-signal-safe calls here.
  const ssize_t ignored = ::write(STDERR_FILENO, g_crash_message, std::strlen(g_crash_message));
  (void)ignored;
  ::_exit(g_crash_code);
}
}  // namespace

void with_crash_guard(const std::string& what, int exit_code, const std::function<void()>& f) {
  std::snprintf(g_crash_message, sizeof g_crash_message, "porosph-mesh: gmsh crashed while %s; nothing was written\n",
                what.c_str());
  g_crash_code = exit_code;
  const int signals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL};
  struct sigaction act {
  }, old[4];
  act.sa_handler = on_crash;
  sigemptyset(&act.sa_mask);
  for (int i = 0; i < 4; ++i) sigaction(signals[i], &act, &old[i]);
  struct Restore {
    const int* s;
    struct sigaction* o;
    ~Restore() {
      for (int i = 0; i < 4; ++i) sigaction(s[i], &o[i], nullptr);
    }
  } restore{signals, old};
  f();
}

}  // namespace porosph::meshing
