#pragma once
// A net exported as C (elman-export --format c) and compiled into a shared
// object, as a gait controller: ode-runner --controller plugin. The object is
// loaded with dlopen and used through its entry table NAME_entry
// (lib/export/export_entry.h), NAME being the file name without folder and
// extension. Each controller keeps its own state, so one loaded plugin
// serves every walk and thread.
#include <cstddef>
#include <string>
#include <vector>

#include "lib/control/gait_io.h"
#include "lib/control/net_gait_controller.h"
#include "lib/export/export_entry.h"
#include "lib/robot/gait_controller.h"

namespace control {

class NetPlugin {
 public:
  // Throws std::runtime_error "PATH: what is wrong" when the object cannot be
  // loaded, has no NAME_entry, another ABI version, or not a gait layout's
  // inputs (InputLayout) and 12 outputs.
  explicit NetPlugin(const std::string& path);
  ~NetPlugin();
  NetPlugin(const NetPlugin&) = delete;
  NetPlugin& operator=(const NetPlugin&) = delete;
  const elman_export_entry& entry() const { return *entry_; }

 private:
  void* handle_ = nullptr;
  const elman_export_entry* entry_ = nullptr;
};

class PluginGaitController : public robot::GaitController {
 public:
  // Uses options' sensor noise; the contexts start as the exported net's
  // reset puts them (the .net file's activations).
  PluginGaitController(const NetPlugin& plugin, const GaitIo& io, const NetGaitControllerOptions& options);
  // Throws std::runtime_error when the net's outputs are not finite.
  robot::Angles targets(const robot::Observation& observation) override;

 private:
  const elman_export_entry& entry_;
  GaitIo io_;
  AngleNoise noise_;
  ImuNoise imu_noise_;
  AccelNoise accel_noise_;
  std::vector<std::max_align_t> state_;  // entry.state_size bytes, aligned for any type
  std::vector<float> inputs_, outputs_;
};

}  // namespace control
