#include "robot_model/tracks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "common/fields.h"
#include "common/option_rules.h"
#include "common/random.h"

namespace wb {

namespace {

using Kind = TrackPiece::Kind;

TrackPiece Straight(double length_m) { return {Kind::kStraight, length_m, 0.0, 0.0, false}; }
TrackPiece Arc(double radius_m, double angle_rad) { return {Kind::kArc, 0.0, radius_m, angle_rad, false}; }

double PieceLength(const TrackPiece& p) {
  switch (p.kind) {
    case Kind::kStraight: return p.length_m;
    case Kind::kArc: return p.radius_m * std::abs(p.angle_rad);
    case Kind::kTurn: return std::abs(p.angle_rad);
  }
  return 0.0;
}

// Pose after progressing `u` (metres, or radians for a turn) into piece `p` from `start`.
Pose2 Advance(const Pose2& start, const TrackPiece& p, double u) {
  Pose2 out = start;
  const double flip = p.reverse ? M_PI : 0.0;
  switch (p.kind) {
    case Kind::kStraight:
      out.x_m += u * std::cos(start.yaw_rad + flip);
      out.y_m += u * std::sin(start.yaw_rad + flip);
      break;
    case Kind::kArc: {
      const double k = (p.angle_rad > 0 ? 1.0 : -1.0) / p.radius_m;  // yaw change per metre
      const double psi0 = start.yaw_rad + flip;
      const double psi = psi0 + k * u;
      out.x_m += (std::sin(psi) - std::sin(psi0)) / k;
      out.y_m += (std::cos(psi0) - std::cos(psi)) / k;
      out.yaw_rad = start.yaw_rad + k * u;
      break;
    }
    case Kind::kTurn:
      out.yaw_rad += (p.angle_rad > 0 ? 1.0 : -1.0) * u;
      break;
  }
  return out;
}

// The robot's yaw rate per unit of progress, and its forward speed per unit of progress.
void RatesPerProgress(const TrackPiece& p, double* vx_per, double* wz_per) {
  switch (p.kind) {
    case Kind::kStraight: *vx_per = p.reverse ? -1.0 : 1.0; *wz_per = 0.0; break;
    case Kind::kArc:
      *vx_per = p.reverse ? -1.0 : 1.0;
      *wz_per = (p.angle_rad > 0 ? 1.0 : -1.0) / p.radius_m;
      break;
    case Kind::kTurn: *vx_per = 0.0; *wz_per = p.angle_rad > 0 ? 1.0 : -1.0; break;
  }
}

// All pieces of the track with the loop (or random element) each belongs to.
std::vector<std::pair<TrackPiece, int>> LoopedPieces(const TrackOptions& options) {
  std::vector<std::pair<TrackPiece, int>> pieces;
  if (options.name == "spin") {
    for (int loop = 0; loop < options.loops; ++loop) {
      const double turns = 2.0 + (loop == 0 ? options.spin_warmup_turns : 0);
      pieces.push_back({{Kind::kTurn, 0.0, 0.0, 2.0 * M_PI * turns, false}, loop});
    }
  } else if (options.name == "random") {
    RandomStream rng(options.seed, "track/random");
    const std::array<const char*, 3> elements = {"circle", "u_shape", "eight"};
    for (int loop = 0; loop < options.loops; ++loop) {
      std::vector<TrackPiece> element = LoopPieces(elements[rng.NextU64() % elements.size()]);
      if (rng.Uniform01() < 0.5) element = Retrace(element);
      for (const TrackPiece& p : element) pieces.push_back({p, loop});
    }
  } else {
    const std::vector<TrackPiece> loop_pieces = LoopPieces(options.name);
    for (int loop = 0; loop < options.loops; ++loop) {
      for (const TrackPiece& p : loop_pieces) pieces.push_back({p, loop});
    }
  }
  return pieces;
}

}  // namespace

const std::vector<std::string>& TrackNames() {
  static const std::vector<std::string> names = {"line", "circle", "u_shape", "eight", "random", "spin"};
  return names;
}

std::vector<TrackPiece> LoopPieces(const std::string& name) {
  const double q = M_PI / 2.0;
  if (name == "circle") {
    return {Straight(4.5), Arc(1.0, -q), Straight(1.5), Arc(1.0, -q),
            Straight(4.5), Arc(1.0, -q), Straight(1.5), Arc(1.0, -q)};
  }
  if (name == "eight") {
    return {Straight(4.5), Arc(1.0, -q), Straight(1.5), Arc(1.0, -q), Straight(4.5),
            Arc(1.0, -q),  Straight(1.5), Arc(1.0, 4.0 * q), Arc(1.0, -q)};
  }
  if (name == "u_shape") {
    std::vector<TrackPiece> out = {Straight(4.5), Arc(1.0, -q), Straight(1.5), Arc(1.0, -q), Straight(4.5)};
    const std::vector<TrackPiece> back = Retrace(out);
    out.insert(out.end(), back.begin(), back.end());
    return out;
  }
  if (name == "line") {
    TrackPiece back = Straight(7.0);
    back.reverse = true;
    return {Straight(3.5), back, Straight(3.5)};
  }
  throw std::invalid_argument("no loop pieces for track '" + name + "'");
}

std::vector<TrackPiece> Retrace(const std::vector<TrackPiece>& pieces) {
  std::vector<TrackPiece> out(pieces.rbegin(), pieces.rend());
  for (TrackPiece& p : out) {
    p.reverse = !p.reverse;
    p.angle_rad = -p.angle_rad;
  }
  return out;
}

double Track::Segment::ProgressAt(double tau_s, double* rate) const {
  // Trapezoid (or triangle when the run is short) with peak `peak_rate`.
  const double t_ramp = peak_rate / accel;
  const double d_ramp = 0.5 * accel * t_ramp * t_ramp;
  double s, v;
  if (2.0 * d_ramp >= total) {
    const double t_half = std::sqrt(total / accel);
    if (tau_s < t_half) {
      v = accel * tau_s;
      s = 0.5 * accel * tau_s * tau_s;
    } else {
      const double r = std::max(0.0, 2.0 * t_half - tau_s);
      v = accel * r;
      s = total - 0.5 * accel * r * r;
    }
  } else {
    const double t_cruise = (total - 2.0 * d_ramp) / peak_rate;
    if (tau_s < t_ramp) {
      v = accel * tau_s;
      s = 0.5 * accel * tau_s * tau_s;
    } else if (tau_s < t_ramp + t_cruise) {
      v = peak_rate;
      s = d_ramp + peak_rate * (tau_s - t_ramp);
    } else {
      const double r = std::max(0.0, 2.0 * t_ramp + t_cruise - tau_s);
      v = accel * r;
      s = total - 0.5 * accel * r * r;
    }
  }
  *rate = v;
  return std::clamp(s, 0.0, total);
}

double Track::Segment::TimeAt(double progress) const {
  // ProgressAt is monotonic: bisection is simple and exact enough (1e-9 s).
  double lo = 0.0, hi = duration_s, rate;
  for (int i = 0; i < 64; ++i) {
    const double mid = 0.5 * (lo + hi);
    (ProgressAt(mid, &rate) < progress ? lo : hi) = mid;
  }
  return t0_s + hi;
}

bool TrackOptions::IsValid(std::string* why) const {
  const auto& names = TrackNames();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const bool finite_start = !start || (std::isfinite(start->x_m) && std::isfinite(start->y_m) &&
                                       std::isfinite(start->yaw_rad));
  return Require(std::find(names.begin(), names.end(), name) != names.end(),
                 "unknown track '" + name + "': expected one of " + list, why) &&
         RequireAtLeast(loops, 1, "loops", why) &&
         RequirePositive(speed_mps, "speed_mps", why) &&
         RequirePositive(spin_rate_radps, "spin_rate_radps", why) &&
         RequirePositive(accel_mps2, "accel_mps2", why) &&
         RequirePositive(spin_accel_radps2, "spin_accel_radps2", why) &&
         RequireNotNegative(settle_s, "settle_s", why) &&
         RequireNotNegative(spin_warmup_turns, "spin_warmup_turns", why) &&
         Require(finite_start, "start must be a finite pose", why);
}

Track MakeTrack(const TrackOptions& options) {
  ThrowUnlessValid(__func__, options);
  Track track;
  track.name_ = options.name;
  track.loops_ = options.loops;
  track.start_ = options.start ? *options.start : options.name == "line" ? Pose2{0.0, 1.02, 0.0} : Pose2{};
  track.AddSegments(LoopedPieces(options), options);
  track.FindLoopStarts();
  return track;
}

void Track::AddSegments(const std::vector<std::pair<TrackPiece, int>>& pieces, const TrackOptions& options) {
  double t = options.settle_s;
  Pose2 pose = start_;
  for (size_t i = 0; i < pieces.size();) {
    Segment seg;
    seg.turn = pieces[i].first.kind == Kind::kTurn;
    seg.peak_rate = seg.turn ? options.spin_rate_radps : options.speed_mps;
    seg.accel = seg.turn ? options.spin_accel_radps2 : options.accel_mps2;
    const bool reverse = pieces[i].first.reverse;
    for (; i < pieces.size(); ++i) {
      const TrackPiece& p = pieces[i].first;
      if ((p.kind == Kind::kTurn) != seg.turn || (!seg.turn && p.reverse != reverse)) break;
      seg.piece_start.push_back(seg.total);
      seg.piece_pose.push_back(pose);
      seg.piece_loop.push_back(pieces[i].second);
      seg.pieces.push_back(p);
      pose = Advance(pose, p, PieceLength(p));
      seg.total += PieceLength(p);
    }
    seg.t0_s = t;
    const double t_ramp = seg.peak_rate / seg.accel;
    seg.duration_s = seg.total >= seg.peak_rate * t_ramp ? seg.total / seg.peak_rate + t_ramp
                                                          : 2.0 * std::sqrt(seg.total / seg.accel);
    t += seg.duration_s;
    if (!seg.turn) length_m_ += seg.total;
    segments_.push_back(std::move(seg));
  }
  duration_s_ = t + options.settle_s;
}

void Track::FindLoopStarts() {
  loop_start_s_.assign(static_cast<size_t>(loops_), 0.0);
  int next_loop = 0;
  for (const Segment& seg : segments_) {
    for (size_t k = 0; k < seg.pieces.size(); ++k) {
      if (seg.piece_loop[k] == next_loop) {
        loop_start_s_[static_cast<size_t>(next_loop)] = next_loop == 0 ? 0.0 : seg.TimeAt(seg.piece_start[k]);
        ++next_loop;
      }
    }
  }
}

double Track::TimeAfterTurning_s(double turned_rad) const {
  double before_rad = 0.0;  // turned in the turning segments before this one
  for (const Segment& seg : segments_) {
    if (!seg.turn) continue;
    if (before_rad + seg.total >= turned_rad) return seg.TimeAt(turned_rad - before_rad);
    before_rad += seg.total;
  }
  return duration_s_;
}

TrackSample Track::At(double t_s) const {
  TrackSample sample;
  sample.pose = start_;
  if (segments_.empty() || t_s < segments_.front().t0_s) return sample;
  // Last segment that has started.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                             [](double t, const Segment& s) { return t < s.t0_s; });
  const Segment& seg = *(it - 1);
  double rate = 0.0;
  const double progress = seg.ProgressAt(std::min(t_s - seg.t0_s, seg.duration_s), &rate);
  size_t k = static_cast<size_t>(std::upper_bound(seg.piece_start.begin(), seg.piece_start.end(), progress) -
                                 seg.piece_start.begin());
  k = k == 0 ? 0 : k - 1;
  const TrackPiece& piece = seg.pieces[k];
  sample.pose = Advance(seg.piece_pose[k], piece, progress - seg.piece_start[k]);
  double vx_per = 0.0, wz_per = 0.0;
  RatesPerProgress(piece, &vx_per, &wz_per);
  sample.vx_mps = vx_per * rate;
  sample.wz_radps = wz_per * rate;
  sample.loop = seg.piece_loop[k];
  return sample;
}

}  // namespace wb
