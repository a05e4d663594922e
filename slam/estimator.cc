#include "slam/estimator.h"

#include <stdexcept>

#include "common/fields.h"
#include "slam/core/core_estimator.h"
#include "slam/thesis/thesis_estimator.h"

namespace wb {

namespace {

[[noreturn]] void ThrowUnknown(const std::string& name) {
  throw std::invalid_argument("unknown estimator '" + name + "': expected odometry, thesis or core");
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

std::unique_ptr<Estimator> MakeEstimator(const std::string& name, double voxel_size_m,
                                         const nlohmann::json& overrides) {
  if (!overrides.is_object()) throw std::invalid_argument("estimator parameters must be a JSON object");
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
  if (estimator == "odometry") return {};
  if (estimator == "core") return ListFields(CoreOptions{});
  if (estimator == "thesis") return ListFields(ThesisOptions{});
  ThrowUnknown(estimator);
}

}  // namespace wb
