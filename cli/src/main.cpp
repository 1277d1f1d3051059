// locogen: the command-line interface (README "The CLI"); one file per command in commands/.
// Exit codes: 0 success (also --help); 2 bad input (unknown names, malformed or non-finite
// numbers, a command line the argument parser rejects, unusable output paths, bad spec, gait or
// torque); 3 singular configuration; 1 internal error or a missing tool.
#include "cli_main.h"

int main(int argc, char** argv) { return locogen::cli::Main(argc, argv); }
