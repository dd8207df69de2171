#pragma once
// The three ways furgather fails, each with its own exit code (README, "Exit codes").
// Messages name the file, the place and the problem: "scene.json: camera.fov: must be in
// (0, 180) degrees, got 0".
#include <stdexcept>
#include <string>

namespace fg {

// Bad input: a file, a field, a flag. Exit code 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The command line itself is wrong. Exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// No usable Vulkan device, a failed Vulkan call, device loss, out of device memory. Exit code 3
// (2 when there is no Vulkan device at all: that is an installation problem, not a failure).
class DeviceError : public std::runtime_error {
public:
    explicit DeviceError(const std::string& what, bool no_device = false)
        : std::runtime_error(what), no_device_(no_device) {}
    bool no_device() const { return no_device_; }

private:
    bool no_device_;
};

enum ExitCode : int { kExitOk = 0, kExitInput = 2, kExitDevice = 3 };

} // namespace fg
