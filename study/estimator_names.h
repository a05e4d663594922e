#pragma once

// Estimator names as a study meets them: in a comma-separated list on the
// command line, where an external estimator's command may itself hold
// commas, and in run folder names, where it may hold spaces and slashes.

#include <string>
#include <vector>

namespace wb {

// "odometry,core,exec:python3 est.py --window 1,2" -> odometry, core and
// "exec:python3 est.py --window 1,2": a piece that is neither a built-in
// name nor starts with "exec:" continues the exec: piece before it. Throws
// std::invalid_argument for an empty piece or one that continues nothing
// (it is an unknown estimator).
std::vector<std::string> ParseEstimatorList(const std::string& text);

// The estimator's name in a run folder: the name itself for a built-in
// estimator; for exec:COMMAND, "exec-" + the command with every character
// other than letters, digits, '.', '-' and '_' turned into '_' (runs of them
// into one), cut to 40, + "-" + the first 8 hex digits of the command's
// SHA-256, so two commands never share a folder.
std::string EstimatorFolderName(const std::string& estimator);

}  // namespace wb
