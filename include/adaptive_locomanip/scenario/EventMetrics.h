#pragma once
// The velocity dip and recovery after each scenario event (an object event, or the terrain under the
// robot or under the object changing friction or slope). Per event at t_e:
//   recovery_time_s: the first t_r >= t_e from which the 0.5 s moving mean of the forward velocity stays
//     within kRecoveryTolerance of the command for kRecoveryHold, minus t_e; absent (NaN) when the run
//     ends before that;
//   vx_min / vx_max: extremes of that moving mean from t_e to t_r + kRecoveryHold (the run's end without
//     recovery).
// Kinds: friction_under_object: the friction under the object's centre changes; friction_under_object_front:
//   under the centre of its front face (the face ahead along the commanded direction), the moment the
//   box starts to cross a patch edge (paper Fig. 4: the dip of a box pushed onto grass).
// A streaming computation: each event keeps a few numbers updated tick by tick (no sample is kept), so the
// memory is fixed at construction and record() never allocates, however long the robot runs. The results
// are those of the keep-every-sample computation it replaced, bit for bit (test_event_metrics_streaming).
// At most kMaxTerrainEvents terrain changes are tracked; later ones are counted in droppedEvents().
#include <cstddef>
#include <string>
#include <vector>

#include "adaptive_locomanip/common/Types.h"
#include "adaptive_locomanip/scenario/ScenarioTypes.h"

namespace adaptive_locomanip {

struct EventMetric {
  double t = 0.0;
  // add_mass | remove | place_ahead | friction_under_robot | friction_under_object |
  // friction_under_object_front | slope_under_robot
  std::string kind;
  double vx_min = 0.0, vx_max = 0.0;
  double recovery_time_s = 0.0;  // NaN: not recovered before the run ended
};

class EventMetrics {
 public:
  static constexpr double kRecoveryTolerance = 0.03;  // m/s around the command
  static constexpr double kRecoveryHold = 1.0;        // s the moving mean must stay within it
  // Terrain changes tracked per run (the scenarios have at most a handful; a robot pacing across a patch
  // edge for hours must not grow the record): reserved at construction.
  static constexpr std::size_t kMaxTerrainEvents = 256;

  // The object's scheduled events; object_follows_ground: the object has no friction of its own, so a
  // friction change under it is an event too.
  EventMetrics(const TerrainSpec& terrain, const std::vector<ObjectEvent>& object_events, bool object_follows_ground);
  // One tick: time after the step, the forward velocity's moving mean, the commanded speed along it, the
  // trunk's and (if any) the object's position and, if known, the centre of its front face. No allocation.
  void record(double t, double v_mean, double v_cmd, const Vec3& trunk, bool has_object, const Vec3& object,
              const Vec3* object_front = nullptr);
  std::vector<EventMetric> finish() const;
  // Terrain changes beyond kMaxTerrainEvents, not in finish().
  long droppedEvents() const { return dropped_; }

 private:
  // One event's running state: waiting for its time, then following the moving mean until it has stayed
  // in the band for kRecoveryHold (done) or the run ends.
  struct Tracker {
    enum class State { Pending, Active, Done };
    double t = 0.0;
    const char* kind = "";
    State state = State::Pending;
    double first_t = 0.0;     // the first sample at or after t
    double start_t = 0.0;     // where the current stretch within the band began
    bool restart = false;     // the last sample was outside the band: the next one inside starts a stretch
    double vx_min = 0.0, vx_max = 0.0;
    double recovery_time_s = 0.0;
    void update(double ts, double v_mean, double v_cmd);
  };
  Tracker* add(double t, const char* kind);  // nullptr: no room left (counted in dropped_)

  TerrainSpec terrain_;
  bool object_follows_ground_;
  std::vector<Tracker> events_;  // object events, then terrain changes in time order; capacity fixed
  std::size_t capacity_ = 0;
  long dropped_ = 0;
  bool have_prev_ = false;
  double robot_mu_ = 0.0, robot_slope_ = 0.0, object_mu_ = 0.0;
  bool have_front_ = false;
  double front_mu_ = 0.0;
};

}  // namespace adaptive_locomanip
