#include "lib/control/plugin_gait_controller.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace control {

NetPlugin::NetPlugin(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string symbol = p.stem().string() + "_entry";
  // A bare file name is a file here, not a library on the search path.
  const std::string where = p.has_parent_path() ? path : "./" + path;
  handle_ = dlopen(where.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error(path + ": cannot load: " + dlerror());
  entry_ = static_cast<const elman_export_entry*>(dlsym(handle_, symbol.c_str()));
  std::string problem;
  if (!entry_) problem = "no symbol " + symbol + " (elman-export --name must be the file's name)";
  else if (entry_->abi_version != 1)
    problem = symbol + ": ABI version " + std::to_string(entry_->abi_version) + ", this ode-runner reads 1";
  else if (entry_->outputs != kGaitOutputs)
    problem = "a gait net needs " + std::to_string(kGaitOutputs) + " outputs, this one has " +
              std::to_string(entry_->outputs);
  else
    try {
      InputLayout::for_inputs(entry_->inputs, "net");
    } catch (const std::invalid_argument& e) {
      problem = e.what();
    }
  if (!problem.empty()) {
    dlclose(handle_);
    throw std::runtime_error(path + ": " + problem);
  }
}

NetPlugin::~NetPlugin() { dlclose(handle_); }

PluginGaitController::PluginGaitController(const NetPlugin& plugin, const GaitIo& io,
                                           const NetGaitControllerOptions& options)
    : entry_(plugin.entry()),
      io_(io),
      noise_(options.sensor_noise_deg, options.noise_seed, "sensor noise"),
      imu_noise_(options.imu_noise_deg, options.noise_seed, "IMU noise"),
      accel_noise_(options.imu_noise_deg, io.gravity(), options.noise_seed, "IMU noise"),
      state_((entry_.state_size + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t)),
      inputs_(io.inputs()),
      outputs_(kGaitOutputs) {
  if (entry_.inputs != io.inputs())
    throw std::invalid_argument("plugin: " + std::to_string(entry_.inputs) + " inputs, but the gait rule gives " +
                                std::to_string(io.inputs()));
  entry_.reset(state_.data());
}

robot::Angles PluginGaitController::targets(const robot::Observation& observation) {
  // The same encoding and float conversion as NetGaitController.
  SensorReading reading = sensor_reading(observation);
  reading.angles = noise_(reading.angles);
  reading.imu = imu_noise_(reading.imu);
  if (io_.layout().has("accel")) reading.acceleration = accel_noise_(reading.acceleration);
  const GaitInputs in = io_.encode(reading);
  std::copy(in.begin(), in.end(), inputs_.begin());
  entry_.step(state_.data(), inputs_.data(), outputs_.data());
  return decode_outputs(io_, outputs_, observation.time);
}

}  // namespace control
