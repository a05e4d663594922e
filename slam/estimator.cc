#include "slam/estimator.h"

#include <stdexcept>

#include "common/fields.h"
#include "slam/core/core_estimator.h"
#include "slam/external/external_estimator.h"
#include "slam/thesis/thesis_estimator.h"

namespace wb {

namespace {

[[noreturn]] void ThrowUnknown(const std::string& name) {
  throw std::invalid_argument("unknown estimator '" + name + "': expected odometry, thesis, core or exec:COMMAND");
}

// The estimator's options, defaults replaced by 'overrides', from its typed factory.
template <typename Options, typename Factory>
std::unique_ptr<Estimator> FromJson(const std::string& name, double voxel_size_m, const nlohmann::json& overrides,
                                    Factory make) {
  if (!(voxel_size_m > 0.0)) throw std::invalid_argument("voxel size must be positive");
  Options options;
  ApplyJsonFields(overrides, "estimator '" + name + "'", &options);
  return make(options, voxel_size_m);
}

}  // namespace

bool IsExternalEstimator(const std::string& name) { return name.rfind(kExternalEstimatorPrefix, 0) == 0; }

bool IsBuiltInEstimator(const std::string& name) { return name == "odometry" || name == "thesis" || name == "core"; }

std::unique_ptr<Estimator> MakeEstimator(const std::string& name, double voxel_size_m,
                                         const nlohmann::json& overrides, double reply_timeout_s) {
  if (!overrides.is_object()) throw std::invalid_argument("estimator parameters must be a JSON object");
  if (IsExternalEstimator(name)) {
    ExternalEstimatorOptions options;
    options.command = name.substr(std::string(kExternalEstimatorPrefix).size());
    options.reply_timeout_s = reply_timeout_s;
    options.parameters = overrides;
    return MakeExternalEstimator(options, voxel_size_m);
  }
  if (name == "odometry") {
    if (!overrides.empty()) {
      throw std::invalid_argument("estimator 'odometry' has no parameters; got '" + overrides.dump() + "'");
    }
    return MakeOdometryEstimator(voxel_size_m);
  }
  if (name == "core") return FromJson<CoreOptions>(name, voxel_size_m, overrides, MakeCoreEstimator);
  if (name == "thesis") return FromJson<ThesisOptions>(name, voxel_size_m, overrides, MakeThesisEstimator);
  ThrowUnknown(name);
}

std::vector<FieldDescription> EstimatorParameterList(const std::string& estimator) {
  if (estimator == "odometry" || IsExternalEstimator(estimator)) return {};
  if (estimator == "core") return ListFields(CoreOptions{});
  if (estimator == "thesis") return ListFields(ThesisOptions{});
  ThrowUnknown(estimator);
}

}  // namespace wb
