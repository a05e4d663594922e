// Hostile options: estimator parameters (JSON objects from --slam-params),
// fault plans (--faults) and whisker configurations (--config). The first
// byte picks the parser. A rejection is std::invalid_argument (or a JSON
// parse error); anything else escaping is a bug.

#include <cstdint>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "robot_model/whisker_configurations.h"
#include "slam/estimator.h"
#include "whisker_model/sensor_faults.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: {
        const nlohmann::json overrides = nlohmann::json::parse(text);
        for (const char* name : {"odometry", "thesis", "core"}) {
          try {
            wb::MakeEstimator(name, 0.01, overrides);
          } catch (const std::invalid_argument&) {
          }
        }
        break;
      }
      case 1: wb::ParseSensorFaultPlan(text, 1); break;
      case 2: wb::ParseWhiskerConfiguration(text); break;
    }
  } catch (const nlohmann::json::exception&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
