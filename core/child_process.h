// Another program run as a child process (folar reproduce's chart script), so that an
// interruption stops both: Ctrl-C or a SIGTERM while the child runs stops the child, flushes
// standard output, and ends this process by the same signal (a shell sees exit status 130 for
// Ctrl-C), instead of being ignored until the child ends as with std::system.
#pragma once

#include <string>
#include <vector>

namespace folar {

// Runs argv[0] (a path; not searched on PATH) with the arguments argv[1...], its standard error
// sent to its standard output (this process's, or /dev/null when quiet). The child runs in its
// own process group (a terminal's Ctrl-C reaches this process, which stops the child) and is
// killed if this process dies. Returns the child's exit code, 128 + N when a signal N ended it,
// or 127 when it could not be started.
int runChild(const std::vector<std::string>& argv, bool quiet = false);

}  // namespace folar
