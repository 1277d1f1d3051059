// locogen's command line as a function, so that the CLI's contract runs in process
// (tests/cli/contract_test.cpp) as well as in the executable (main.cpp).
#pragma once

namespace locogen::cli {

/// Parses argv (argv[0] the program), runs the command, and returns the exit code. Writes to
/// std::cout and std::cerr; never throws.
int Main(int argc, char** argv);

}  // namespace locogen::cli
