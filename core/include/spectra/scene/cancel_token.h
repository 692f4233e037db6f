#pragma once
// A flag one thread raises to stop work that other threads check at safe points: between tiles
// of a render, between the shapes of a scene being built, and inside Embree's BVH build.
#include <atomic>
#include <stdexcept>

namespace spectra {

class CancelToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

// Thrown by work that stopped because its CancelToken was raised (build_scene); nothing it made
// is kept.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace spectra
