#pragma once
// Exit codes of `porosph`, for scripts. Documented in README.md.
namespace porosph::exit_code {
constexpr int ok = 0;
constexpr int internal = 1;    // a bug: please report
constexpr int usage = 2;       // bad command line
constexpr int bad_case = 3;    // the case file or its inputs are invalid
constexpr int failed_run = 4;  // the simulation blew up or lost particles
constexpr int io = 5;          // a file could not be read or written
constexpr int no_device = 6;   // the requested backend cannot run here
}  // namespace porosph::exit_code
