#include "vmnav/sim/pipelined_sim.h"

#include <utility>

namespace vmnav {

SimFrameState frameState(const Simulator& sim) {
  SimFrameState s;
  s.odometry = sim.odometry();
  s.wMr = sim.wMr();
  s.wPr = toPose2D(s.wMr);
  s.collided = sim.collided();
  s.exposure_gain = sim.exposureGain();
  return s;
}

PipelinedSimStream::PipelinedSimStream(Simulator& sim) : sim_(sim) {
  state_ = frameState(sim_);
  command_ = sim_.command();
  // From now on only the worker renders (a GL context is current in one thread).
  sim_.renderer().releaseContext();
  worker_ = std::thread([this] { work(); });
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = true;
  }
  cv_.notify_all();
}

PipelinedSimStream::~PipelinedSimStream() { finish(); }

void PipelinedSimStream::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return job_ || stop_; });
    if (!job_) break;  // stop_, nothing left to simulate
    lock.unlock();
    Frame frame;
    SimFrameState state;
    std::exception_ptr error;
    try {
      sim_.advance(1.0 / sim_.options().camera_rate);
      frame.timestamp = sim_.time();
      frame.image = sim_.renderGray();
      state = frameState(sim_);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    ready_ = std::move(frame);
    ready_state_ = state;
    error_ = error;
    job_ = false;
    done_ = true;
    cv_.notify_all();
  }
  lock.unlock();
  sim_.renderer().releaseContext();
}

std::optional<Frame> PipelinedSimStream::next() {
  if (finished_) return std::nullopt;
  Frame frame;
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return done_; });
    done_ = false;
    error = std::exchange(error_, nullptr);
    if (!error) {
      frame = std::move(ready_);
      state_ = ready_state_;
      // The worker is idle: the period after this frame runs with the last
      // command sent (before this frame is processed).
      sim_.setCommand(command_);
      job_ = true;
    }
  }
  if (error) {
    finish();
    std::rethrow_exception(error);
  }
  cv_.notify_all();
  frame.index = index_++;
  return frame;
}

void PipelinedSimStream::send(const VelocityCommand& command) { command_ = command; }

Odometry PipelinedSimStream::odometry() const { return state_.odometry; }

void PipelinedSimStream::finish() {
  if (finished_) return;
  finished_ = true;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !job_; });
    stop_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

}  // namespace vmnav
