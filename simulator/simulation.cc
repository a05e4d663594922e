#include "simulator/simulation.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace wb {

namespace {

Eigen::Isometry3d PoseToIsometry(const Pose2& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, 0.0);
  T.linear() = Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Pose2 IsometryToPose(const Eigen::Isometry3d& T) {
  return {T.translation().x(), T.translation().y(), std::atan2(T.linear()(1, 0), T.linear()(0, 0))};
}

int TicksPerFrame(const SimulationOptions& options) {
  return static_cast<int>(std::lround(1.0 / (options.sensor_rate_hz * options.world.dt_s)));
}

}  // namespace

void ValidateSimulationOptions(const SimulationOptions& options) {
  if (!(options.sensor_rate_hz > 0.0) || !(options.world.dt_s > 0.0)) {
    throw std::invalid_argument("sensor rate and physics time step must be positive");
  }
  const double ratio = 1.0 / (options.sensor_rate_hz * options.world.dt_s);
  if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9) {
    throw std::invalid_argument("sensor rate " + std::to_string(options.sensor_rate_hz) +
                                " Hz must divide the physics rate " + std::to_string(1.0 / options.world.dt_s) +
                                " Hz (e.g. 100, 50, 20 or 10 Hz)");
  }
  std::string error;
  if (options.max_duration_s < 0.0) throw std::invalid_argument("max duration must not be negative");
  if (!options.hall.IsValid(&error)) throw std::invalid_argument("hall sensor options: " + error);
  MakeTrack(options.track);  // throws for an unknown track or loops < 1
  if (options.mast_faults.dropped_frame_fraction != 0.0) {
    throw std::invalid_argument("mast faults: dropped frames are a replay fault (--faults), not a mast fault");
  }
  for (const SensorFault& f : options.mast_faults.faults) {
    if (!IsMechanical(f.kind)) {
      throw std::invalid_argument("mast faults: '" + SensorFaultKindName(f.kind) +
                                  "' is a fault of the Hall unit; expected broken or stuck (unit faults are injected "
                                  "at replay with --faults)");
    }
  }
}

SimulationStats Simulate(const SimulationOptions& options, const std::function<void(const SimFrame&)>& on_frame,
                         const std::function<void(double)>& on_progress) {
  ValidateSimulationOptions(options);
  const Track track = MakeTrack(options.track);
  World world(options.world);
  const ArenaBodies arena = BuildArena(world, options.arena, options.seed);
  Rm3Robot robot(world, options.robot, PoseToIsometry(track.start()));
  OdometrySensors odometry(options.seed, options.odometry, options.robot.kinematics, PoseToIsometry(track.start()));
  std::vector<HallSensor> hall;
  hall.reserve(kNumWhiskers);
  for (int w = 0; w < kNumWhiskers; ++w) {
    hall.emplace_back(options.hall_geometry, DrawHallUnitVariation(options.seed, w, options.hall), options.hall,
                      options.seed, w);
  }

  const int ticks_per_frame = TicksPerFrame(options);
  const double frame_dt_s = ticks_per_frame * options.world.dt_s;
  const double duration_s =
      options.max_duration_s > 0.0 ? std::min(options.max_duration_s, track.duration_s()) : track.duration_s();
  const int64_t num_frames = static_cast<int64_t>(std::floor(duration_s / frame_dt_s + 1e-9)) + 1;
  SimulationStats stats;
  Eigen::Vector3d previous_v_world = Eigen::Vector3d::Zero();
  double active_sum = 0.0;
  double odom_squared_error_sum = 0.0;
  int current_loop = 0;
  int64_t last_progress_s = -1;
  std::vector<bool> mast_fault_applied(options.mast_faults.faults.size(), false);

  for (int64_t frame_index = 0; frame_index < num_frames; ++frame_index) {
    const double t_s = world.time_s();
    for (size_t i = 0; i < options.mast_faults.faults.size(); ++i) {
      const SensorFault& fault = options.mast_faults.faults[i];
      if (!mast_fault_applied[i] && t_s >= fault.start_s) {
        robot.ApplyMastFault(world, fault.target, fault.kind);
        mast_fault_applied[i] = true;
      }
    }
    // Sense.
    robot.UpdateWhiskerActivity(world);
    SimFrame frame;
    frame.stamp_ns = world.tick() * static_cast<int64_t>(std::llround(options.world.dt_s * 1e9));
    frame.T_world_robot = robot.T_world_robot();
    frame.v_robot_mps = robot.v_robot_mps();
    frame.w_robot_radps = robot.w_robot_radps();
    const Eigen::Matrix3d R_world_robot = frame.T_world_robot.linear();
    const Eigen::Vector3d v_world = R_world_robot * frame.v_robot_mps;
    const Eigen::Vector3d a_world = frame_index == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d((v_world - previous_v_world) / frame_dt_s);
    previous_v_world = v_world;
    const Eigen::Vector3d specific_force_robot =
        R_world_robot.transpose() * (a_world - Eigen::Vector3d(0, 0, -options.world.gravity_mps2));
    frame.screw_cmd_radps = robot.screw_command_radps();
    frame.screw_angle_rad = robot.screw_angle_rad();
    const bool standing_still = t_s < options.track.settle_s;
    odometry.Update(frame_dt_s, robot.screw_speed_radps(), frame.w_robot_radps, specific_force_robot, standing_still,
                    &frame);
    frame.in_contact = robot.WhiskerContacts(world.bullet());
    for (int w = 0; w < kNumWhiskers; ++w) {
      const WhiskerMast& mast = robot.mast(w);
      const Eigen::Vector3d u = mast.MastDirWhisker();
      const WhiskerMount& mount = robot.mounts()[static_cast<size_t>(w)];
      frame.hall_lsb[static_cast<size_t>(w)] = hall[static_cast<size_t>(w)].Read(u);
      frame.tip_robot_m[static_cast<size_t>(w)] = mount.T_robot_whisker * (mount.mast_length_m * u);
      frame.deflection_rad[static_cast<size_t>(w)] = mast.DeflectionRad();
    }
    active_sum += robot.NumActiveWhiskers();
    const TrackSample reference = track.At(t_s);
    if (reference.loop != current_loop) {
      stats.odom_rmse_at_loop_end_m.push_back(std::sqrt(odom_squared_error_sum / static_cast<double>(stats.frames)));
      current_loop = reference.loop;
    }
    odom_squared_error_sum +=
        (frame.T_world_robot.translation() - frame.T_odom_robot.translation()).head<2>().squaredNorm();
    stats.max_track_error_m =
        std::max(stats.max_track_error_m, std::hypot(reference.pose.x_m - frame.T_world_robot.translation().x(),
                                                     reference.pose.y_m - frame.T_world_robot.translation().y()));
    on_frame(frame);
    ++stats.frames;
    if (on_progress && static_cast<int64_t>(t_s) != last_progress_s) {
      last_progress_s = static_cast<int64_t>(t_s);
      on_progress(std::min(1.0, t_s / duration_s));
    }
    if (frame_index + 1 == num_frames) break;

    // Control at the sensor rate, then physics until the next frame.
    const Twist2 command = FollowTrack(reference, IsometryToPose(frame.T_world_robot), options.follower);
    std::array<double, kNumScrews> screw_radps = InverseKinematics(options.robot.kinematics, command);
    // RM3 motors take integer RPM goals (robominer_msgs MotorModuleCommand).
    for (double& w : screw_radps) w = std::round(w * 60.0 / (2.0 * M_PI)) * 2.0 * M_PI / 60.0;
    robot.SetScrewCommand(screw_radps);
    for (int k = 0; k < ticks_per_frame; ++k) {
      robot.UpdateMotors(options.world.dt_s);
      MoveObstacles(options.arena, arena, world.time_s() + options.world.dt_s);
      world.Step();
    }
  }
  stats.odom_rmse_at_loop_end_m.push_back(std::sqrt(odom_squared_error_sum / static_cast<double>(stats.frames)));
  stats.physics_ticks = world.tick();
  stats.simulated_s = world.time_s();
  stats.mean_active_whiskers = active_sum / static_cast<double>(stats.frames);
  if (on_progress) on_progress(1.0);
  return stats;
}

nlohmann::json SimulationOptionsToJson(const SimulationOptions& o) {
  nlohmann::json j;
  j["seed"] = o.seed;
  j["track"] = {{"name", o.track.name}, {"loops", o.track.loops}, {"speed_mps", o.track.speed_mps},
                {"spin_rate_radps", o.track.spin_rate_radps}, {"settle_s", o.track.settle_s}};
  j["sensor_rate_hz"] = o.sensor_rate_hz;
  j["physics"] = {{"dt_s", o.world.dt_s}, {"solver_iterations", o.world.solver_iterations},
                  {"floor_roughness_stddev_m", o.arena.floor.roughness_stddev_m}};
  j["robot"] = {{"mass_kg", o.robot.chassis_mass_kg},
                {"traction_coefficient", o.robot.traction_coefficient},
                {"traction_slip_velocity_mps", o.robot.traction_slip_velocity_mps},
                {"thread_friction_coefficient", o.robot.thread_friction_coefficient},
                {"screw_y_m", o.robot.screw_y_m},
                {"kinematics", {{"radius_m", o.robot.kinematics.radius_m},
                                {"helix_angle_rad", o.robot.kinematics.helix_angle_rad},
                                {"lx_m", o.robot.kinematics.lx_m},
                                {"ly_m", o.robot.kinematics.ly_m}}}};
  j["whisker"] = {{"stiffness_Nm_per_rad", o.robot.mast.stiffness_Nm_per_rad},
                  {"hinge", o.robot.mast.axisymmetric_hinge ? "axisymmetric" : "per_axis"},
                  {"mast_mass_kg", o.robot.mast.mass_kg},
                  {"mast_length_m", o.robot.layout.mast_length_m},
                  {"bottom_pivot_height_m", o.robot.layout.bottom_pivot_height_m}};
  j["hall"] = {{"noise_sigma_mT", o.hall.noise_sigma_mT}, {"lsb_mT", o.hall.lsb_mT},
               {"linear_range_mT", o.hall.linear_range_mT}, {"fast_8bit_readout", o.hall.fast_8bit_readout},
               {"magnet_diameter_m", o.hall_geometry.magnet.diameter_m},
               {"magnet_height_m", o.hall_geometry.magnet.height_m},
               {"polarization_T", o.hall_geometry.magnet.polarization_T},
               {"pivot_to_magnet_centre_m", o.hall_geometry.pivot_to_magnet_centre_m},
               {"magnet_to_sensor_gap_m", o.hall_geometry.magnet_to_sensor_gap_m}};
  j["odometry"] = {{"encoder_noise_rpm", o.odometry.encoder_noise_rpm},
                   {"gyro_noise_density_radps_sqrt_hz", o.odometry.gyro_noise_density_radps_sqrt_hz},
                   {"gyro_random_walk_radps2_sqrt_hz", o.odometry.gyro_random_walk_radps2_sqrt_hz},
                   {"gyro_turn_on_bias_radps", o.odometry.gyro_turn_on_bias_radps}};
  // Only when set, so the thesis tracks' recorded parameters (and bytes) stay as they were.
  if (o.track.spin_warmup_turns != 0) j["track"]["spin_warmup_turns"] = o.track.spin_warmup_turns;
  if (o.track.seed != TrackOptions{}.seed) j["track"]["seed"] = o.track.seed;
  if (o.track.start) {
    j["track"]["start"] = {{"x_m", o.track.start->x_m}, {"y_m", o.track.start->y_m}, {"yaw_rad", o.track.start->yaw_rad}};
  }
  if (!o.arena.moving_obstacles.empty()) {
    nlohmann::json moving = nlohmann::json::array();
    for (const MovingObstacle& m : o.arena.moving_obstacles) {
      nlohmann::json path = nlohmann::json::array();
      for (const MovingObstacle::Waypoint& w : m.path) path.push_back({w.t_s, w.x_m, w.y_m});
      moving.push_back({{"kind", ObstacleName(m.kind)}, {"yaw_rad", m.yaw_rad}, {"path_t_x_y", path}});
    }
    j["arena"]["moving_obstacles"] = moving;
  }
  if (!o.mast_faults.faults.empty()) j["mast_faults"] = SensorFaultPlanSpec(o.mast_faults);
  if (o.robot.mast.friction != MastOptions{}.friction) j["whisker"]["friction"] = o.robot.mast.friction;
  return j;
}

}  // namespace wb
