// Process exit codes, in documented ranges (Fast Downward style). See README.md "Exit codes".
#pragma once

namespace asymov {

enum ExitCode : int {
  kExitSolved = 0,             // a plan was found and validated
  kExitUnsolvable = 10,        // proven unsolvable symbolically
  kExitGeometricFailure = 11,  // symbolic plans exist but geometric validation failed everywhere
  kExitPlanInvalid = 12,       // a plan given to a validator is not valid
  kExitTimeLimit = 20,         // the time limit (deadline) was hit
  kExitMemoryLimit = 21,       // a memory limit was hit
  kExitInputError = 30,        // bad input: syntax or semantic error in a file or the command line
  kExitUnavailable = 40,       // a needed service (DDS peer) is not there
  kExitInternalError = 50,     // a bug
  kExitInterrupted = 130,      // SIGINT/SIGTERM: the request was cancelled and the process left DDS cleanly
};

}  // namespace asymov
