// Runs another program (the plot scripts of compare/) with an argument vector: no shell, so a
// file or directory name is one argument whatever characters it holds (quotes, ';', spaces).
#pragma once

#include <string>
#include <vector>

namespace ringfrag {

/// Starts `arguments[0]` (a path; not searched in PATH) with `arguments`, waits for it and
/// returns its exit status (-1 if it could not be started or did not exit normally). With
/// `quiet`, its standard output goes to /dev/null.
int run_program(const std::vector<std::string>& arguments, bool quiet);

}  // namespace ringfrag
