#pragma once
// The skating gait's schedule (paper Sec. III-B): the front legs glide; the hind legs take
// turns: push, swing, then all four glide. One half-cycle per hind leg:
//   [push (claw moves back along the glide)] [swing (back to nominal)] [glide]
// The torso leans toward the pushing leg when its push starts and moves into the support
// triangle of the other three legs before the pushing leg lifts off.

namespace skate::plugins::skating {

struct GaitTiming {
  double push{0.45};    // s
  double swing{0.35};   // s
  double glide{0.20};   // s
  double startup{0.6};  // s: initial lean toward the first pushing leg
  double half_cycle() const { return push + swing + glide; }
};

enum class GaitSegment { kStartup, kPush, kSwing, kGlide };

struct GaitPoint {
  GaitSegment segment{GaitSegment::kStartup};
  int pushing_side{0};     // 0: the first hind leg (left), 1: the second (right)
  double segment_time{0};  // s since the segment began
  double segment_duration{0};
  int half_cycle_index{-1};  // -1 during start-up
};

// Where in the gait we are, t seconds after the gait started.
inline GaitPoint LocateInGait(const GaitTiming& timing, double t) {
  GaitPoint g;
  if (t < timing.startup) {
    g.segment = GaitSegment::kStartup;
    g.segment_time = t;
    g.segment_duration = timing.startup;
    return g;
  }
  const double tc = t - timing.startup;
  const int k = static_cast<int>(tc / timing.half_cycle());
  double s = tc - k * timing.half_cycle();
  g.half_cycle_index = k;
  g.pushing_side = k % 2;
  if (s < timing.push) {
    g.segment = GaitSegment::kPush;
    g.segment_duration = timing.push;
  } else if ((s -= timing.push) < timing.swing) {
    g.segment = GaitSegment::kSwing;
    g.segment_duration = timing.swing;
  } else {
    s -= timing.swing;
    g.segment = GaitSegment::kGlide;
    g.segment_duration = timing.glide;
  }
  g.segment_time = s;
  return g;
}

}  // namespace skate::plugins::skating
