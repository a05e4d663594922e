// whiskerbench estimators [NAME]: the estimators, and the parameters one takes
// (--slam-params), listed from its options' Visit: name, type, default, what.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "common/fields.h"
#include "slam/estimator.h"

namespace wb {
namespace {

const char* const kEstimators[][2] = {
    {"odometry", "wheel-and-gyro odometry as the estimate: the baseline every SLAM must beat"},
    {"thesis", "the thesis's lidarslam_ros2 pipeline on whisker contacts"},
    {"core", "our whisker SLAM: contact-episode scans, verified loop closures, a reduced pose graph"}};

void ListEstimators() {
  std::printf("%-10s %s\n", "estimator", "what");
  for (const auto& e : kEstimators) std::printf("%-10s %s\n", e[0], e[1]);
  std::printf("\n'whiskerbench estimators NAME' lists the parameters --slam-params can set.\n");
}

void ListParameters(const std::string& name) {
  const std::vector<FieldDescription> fields = EstimatorParameterList(name);
  if (fields.empty()) {
    std::printf("estimator '%s' has no parameters\n", name.c_str());
    return;
  }
  std::printf("%-34s %-8s %-12s %s\n", "parameter", "type", "default", "what");
  for (const FieldDescription& f : fields) {
    std::printf("%-34s %-8s %-12s %s\n", f.name.c_str(), f.type.c_str(), f.value.dump().c_str(), f.doc.c_str());
  }
}

}  // namespace

void AddEstimatorsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "estimators", "List the estimators, or one estimator's parameters with their defaults (for --slam-params)");
  auto name = std::make_shared<std::string>();
  cmd->add_option("estimator", *name, "odometry, thesis or core");
  cmd->callback([name] { name->empty() ? ListEstimators() : ListParameters(*name); });
}

}  // namespace wb
