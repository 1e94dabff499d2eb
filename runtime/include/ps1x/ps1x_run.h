// ps1x runtime API: run compiled shaders on the bit-defined reference interpreter and on a
// Vulkan device (one the application owns or one ps1x creates), and load, run and
// cross-check scene files. Part of the `runtime` component (ps1x::ps1x); the rules of
// <ps1x/ps1x_compile.h> hold here too (nothing throws, only the C++ standard library is
// included, every function is re-entrant, a Device is used by one thread at a time).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ps1x_compile.h"

namespace ps1x {

// ---------------------------------------------------------------------------------------------
// Inputs of a draw (a full-screen quad, pixel (0, 0) at the top left)

/// An interpolated input as an affine gradient over the quad: at pixel (x, y) of a W x H
/// target, u = (x + 0.5) / W, v = (y + 0.5) / H and the value is
/// top_left + u * (top_right - top_left) + v * (bottom_left - top_left).
struct Varying {
  Float4 top_left{0, 0, 0, 1};
  Float4 top_right{0, 0, 0, 1};
  Float4 bottom_left{0, 0, 0, 1};

  static Varying Constant(const Float4& v) { return {v, v, v}; }
  static Varying Gradient(const Float4& tl, const Float4& tr, const Float4& bl) {
    return {tl, tr, bl};
  }
};

/// A texture's texels as raw codes. Layout: row-major, row 0 first; 3d: x fastest, then y,
/// then the slice; cube: six square faces in the order +X, -X, +Y, -Y, +Z, -Z.
struct TextureImage {
  TextureType type = TextureType::k2d;
  int width = 1;
  int height = 1;  ///< 1 for 1d
  int depth = 1;   ///< slices for 3d, else 1
  TexelFormat format = TexelFormat::kRgba8;
  std::vector<double> codes;  ///< components per texel as the format lists them
};

/// The state of one texture stage (D3DTSS_*).
struct StageBinding {
  /// Null: sampling reads (0, 0, 0, 1) on both backends, whatever the coordinate, filter,
  /// address modes and border (RunVulkan binds a 1x1 texture of that texel).
  std::shared_ptr<const TextureImage> texture;
  Filter filter = Filter::kPoint;
  std::array<AddressMode, 3> address{AddressMode::kWrap, AddressMode::kWrap,
                                     AddressMode::kWrap};  ///< u, v, w
  Float4 border{0, 0, 0, 0};
  /// [M00, M01, M10, M11]: u' = u + M00 du + M10 dv, v' = v + M01 du + M11 dv.
  std::array<float, 4> bumpenv{0, 0, 0, 0};
  float lscale = 0;
  float loffset = 0;
};

/// Everything one draw of a shader reads. Inputs left empty take Direct3D's defaults:
/// v0 (1, 1, 1, 1), v1 (0, 0, 0, 0), texture coordinates (0, 0, 0, 1). The projection of each
/// stage is the one the shader was compiled with (CompileOptions::projected).
struct DrawInputs {
  int width = 1;
  int height = 1;
  std::array<std::optional<Varying>, kNumColors> colors;
  std::array<std::optional<Varying>, kNumTexcoords> texcoords;
  std::array<Float4, kNumConstants> constants{};  ///< SetPixelShaderConstant values
  std::array<StageBinding, kNumStages> stages;
  Float4 clear{0, 0, 0, 0};  ///< the colour a discarded pixel keeps (texkill, alpha test)
  /// The values of the shader's post-shader steps (CompileOptions::alpha_func, fog); unused
  /// when they are off. D3DRS_ALPHAREF, 0..255.
  int alpha_ref = 0;
  /// D3DRS_FOGCOLOR's R, G, B.
  std::array<uint8_t, 3> fog_color{0, 0, 0};
  float fog_start = 0;  ///< linear fog: must be finite and differ from fog_end
  float fog_end = 1;
  float fog_density = 1;  ///< exp, exp2: finite
  /// The fog input d, its x component (fog coordinate, or the factor for FogMode::kFactor);
  /// needed when fog is on.
  std::optional<Varying> fog;
};

// ---------------------------------------------------------------------------------------------
// Running

enum class RunStatus : uint8_t {
  kOk,
  kInvalidInput,  ///< the inputs do not fit the shader (message names what)
  kNoDevice,      ///< no usable Vulkan loader, driver or device
  kDeviceError,   ///< the device lacks a feature or a Vulkan call failed
  kFailed,        ///< ran, but expectations or the cross-check failed
};

/// "ok", "invalid-input", "no-device", "device-error", "failed".
PS1X_API std::string_view RunStatusName(RunStatus status) noexcept;

/// One rendered image, row 0 at the top.
struct PS1X_API Frame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba8;  ///< W x H x 4 (the UNORM8 render target)
  /// Reference: r0 before the UNORM conversion. Vulkan scene runs: rgba8 / 255 (r0 itself
  /// is not read back). RunVulkan: empty.
  std::vector<Float4> color;
  std::vector<uint8_t> discarded;  ///< W x H of 0/1 (may be empty when the shader never discards)
  std::vector<float> depth;        ///< W x H when the shader writes depth, else empty

  std::array<uint8_t, 4> Rgba8At(int x, int y) const noexcept;
  bool DiscardedAt(int x, int y) const noexcept;
};

struct Timing {
  double median_ms = 0;
  double min_ms = 0;
  double max_ms = 0;
  uint32_t runs = 0;
  std::vector<double> samples_ms;  ///< each timed run, in order
};

struct RunResult {
  RunStatus status = RunStatus::kOk;
  std::string error;  ///< one sentence when status is not kOk
  Frame frame;
  std::string device;              ///< "reference" or the Vulkan device's name
  std::vector<std::string> notes;  ///< runtime notes (substituted border colours, ...)
  std::optional<Timing> timing;    ///< Vulkan runs with repeat > 0

  bool ok() const { return status == RunStatus::kOk; }
};

struct ReferenceOptions {
  int threads = 0;  ///< 0 = one per hardware thread; the result does not depend on it
};

/// Runs `shader` on the reference interpreter.
PS1X_API RunResult RunReference(const Shader& shader, const DrawInputs& inputs,
                                const ReferenceOptions& options = {}) noexcept;

/// A Vulkan device ps1x draws on: created by ps1x (headless, no window-system extension) or
/// wrapping the application's own handles (<ps1x/ps1x_vulkan.h>). Opaque.
class Device;

/// Deletes a Device: destroys what ps1x created (a wrapped device is left alone).
struct PS1X_API DeviceDeleter {
  void operator()(Device* device) const noexcept;
};
using DevicePtr = std::unique_ptr<Device, DeviceDeleter>;

struct DeviceOptions {
  bool validation = false;               ///< enable VK_LAYER_KHRONOS_validation when installed
  std::optional<uint32_t> device_index;  ///< among devices with a graphics queue
  /// When not empty, chooses the device instead of device_index: an index ("1") or part of a
  /// name ("llvmpipe", case-insensitive) as ListDevices reports them. An unknown or ambiguous
  /// name is kNoDevice with a sentence listing the devices.
  std::string selection;
};

/// The sentence that rejects a DeviceOptions::selection before any device is created (blank,
/// or an index of more than nine digits), or "" when it can name a device.
PS1X_API std::string DeviceSelectionError(std::string_view selection) noexcept;

/// One physical device as the Vulkan loader reports it, whether ps1x can use it or not.
struct DeviceListing {
  uint32_t index = 0;  ///< DeviceOptions::device_index of a usable device, else its position
  std::string name;
  uint32_t vendor_id = 0;
  std::string vendor;               ///< "NVIDIA", "AMD", "Intel", "Mesa", ... or the id in hex
  std::string type;                 ///< "discrete", "integrated", "virtual", "cpu", "other"
  std::string driver;               ///< the driver's name (Vulkan 1.2), or ""
  std::string driver_info;          ///< the driver's version text, or ""
  uint32_t driver_version = 0;      ///< VkPhysicalDeviceProperties::driverVersion (raw)
  std::string driver_version_text;  ///< decoded by the vendor's scheme ("24.2.8")
  uint32_t api_version = 0;
  std::string api_version_text;  ///< "1.3.289"
  bool usable = false;
  std::string unusable_reason;  ///< why not, when !usable
};

struct DeviceList {
  RunStatus status = RunStatus::kOk;  ///< kNoDevice when there is no Vulkan driver at all
  std::string error;
  std::vector<DeviceListing> devices;  ///< usable ones first, numbered 0, 1, ...
};

/// The devices of a fresh Vulkan instance (none is created).
PS1X_API DeviceList ListDevices() noexcept;

struct DeviceResult {
  DevicePtr device;  ///< set on success
  RunStatus status = RunStatus::kOk;
  std::string error;
};

/// Creates a Vulkan instance and device. Without a loader, driver or device: kNoDevice.
PS1X_API DeviceResult CreateDevice(const DeviceOptions& options = {}) noexcept;

struct DeviceDescription {
  std::string name;
  std::string driver;
  uint32_t api_version = 0;
  bool validation = false;
  uint32_t validation_errors = 0;  ///< messages counted so far (created devices only)
  uint32_t validation_warnings = 0;
  DeviceListing listing;  ///< the device as ListDevices reports it
  std::string summary;    ///< "NAME; driver DRIVER INFO; Vulkan 1.3.289", as reports name it
};
PS1X_API DeviceDescription DescribeDevice(const Device& device) noexcept;

struct VulkanOptions {
  uint32_t repeat = 0;  ///< timed draws after the first; 0 = no timing
};

/// Runs `shader` (compiled with emit_spirv) on `device`. Calls on one Device from several
/// threads are serialized (this holds for RunScene and CheckScene too).
PS1X_API RunResult RunVulkan(Device& device, const Shader& shader, const DrawInputs& inputs,
                             const VulkanOptions& options = {}) noexcept;

// ---------------------------------------------------------------------------------------------
// Scene files (the `ps1x run` / `ps1x check` JSON format)

enum class Backend : uint8_t { kReference, kVulkan };

/// A loaded scene file: its shader compiled for every profile, its textures decoded, its
/// geometry built. Immutable; one Scene may be run and checked from several threads.
class Scene;

/// The budgets a scene must fit before anything large is allocated.
struct SceneLoadOptions {
  int64_t max_frame_pixels = int64_t(2048) * 2048;  ///< width * height (the schema's edge: 4096)
  int64_t max_image_pixels = int64_t(2048) * 2048;  ///< per image texture, from its header
};

struct SceneInfo {
  int width = 0;
  int height = 0;
  int version_code = 0;                 ///< 10 .. 14
  std::vector<std::string> precisions;  ///< the scene's list ("default" when it names none)
  bool has_geometry = false;            ///< a mesh rather than the full-screen quad
};

struct SceneLoad {
  std::shared_ptr<const Scene> scene;  ///< set on success
  RunStatus status = RunStatus::kOk;   ///< kInvalidInput when the scene cannot be loaded
  std::string error;                   ///< the formatted diagnostics, on failure
  std::string diagnostics;             ///< scene and shader diagnostics (warnings too)
  SceneInfo info;
};

/// Loads the scene file at `path`, or scene text held in memory (`name` resolves the scene's
/// relative paths and names it in diagnostics).
PS1X_API SceneLoad LoadScene(const std::string& path,
                             const SceneLoadOptions& options = {}) noexcept;
PS1X_API SceneLoad LoadSceneText(const std::string& name, std::string text,
                                 const SceneLoadOptions& options = {}) noexcept;

struct SceneOptions {
  /// The profile; empty = the scene's first ("default" when it names none).
  std::string precision;
  Backend backend = Backend::kReference;
  /// Vulkan: timed draws after the first. Reference: when not 0, the frame is rendered this
  /// many times and each rendering is timed.
  uint32_t repeat = 0;
};

/// One `expect` entry of the scene and what the run produced there.
struct Probe {
  std::array<int, 2> pixel{};
  std::array<uint8_t, 4> rgba8{};
  Float4 rgba{};
  bool discarded = false;
  bool covered = true;  ///< scenes with geometry: the mesh covers the pixel
  std::optional<float> depth;
  bool applies = true;  ///< false when restricted to other profiles
  bool passed = true;
  std::vector<std::string> failures;
};

struct SceneResult {
  RunStatus status = RunStatus::kOk;  ///< kFailed when an expectation failed
  std::string error;                  ///< one sentence, or the formatted diagnostics
  std::string diagnostics;            ///< scene and shader diagnostics (warnings too)
  std::string precision;
  Frame frame;
  std::string device;
  std::vector<Probe> probes;
  size_t passed = 0;
  size_t failed = 0;
  std::optional<Timing> timing;
  std::vector<uint8_t> covered;  ///< scenes with geometry: W x H of 0/1, the mesh's coverage

  bool ok() const { return status == RunStatus::kOk; }
};

/// Loads the scene file at `path` and runs it. `device` is used for Backend::kVulkan; when
/// null, ps1x creates one for the call.
PS1X_API SceneResult RunScene(const std::string& path, const SceneOptions& options = {},
                              Device* device = nullptr) noexcept;
/// The same for scene text in memory; `name` resolves the scene's relative paths.
PS1X_API SceneResult RunSceneText(const std::string& name, std::string text,
                                  const SceneOptions& options = {},
                                  Device* device = nullptr) noexcept;
/// Runs a loaded scene.
PS1X_API SceneResult RunScene(const Scene& scene, const SceneOptions& options = {},
                              Device* device = nullptr) noexcept;

/// The GPU-versus-reference cross-check of one scene in one profile.
struct CheckResult {
  RunStatus status = RunStatus::kOk;  ///< kFailed when pixels mismatch
  std::string error;
  std::string diagnostics;
  std::string scene;
  std::string precision;
  std::string device;
  int width = 0;
  int height = 0;
  size_t pixels = 0;
  size_t mismatched = 0;
  size_t arithmetic = 0;  ///< mismatches the shader's arithmetic explains
  size_t filtering = 0;   ///< mismatches the texture filter explains
  int max_abs_diff_8bit = 0;
  int tolerance_8bit = 0;
  std::string summary;  ///< one line, as `ps1x check` prints it
  std::string json;     ///< the `ps1x check --json` object of this run
  /// The images and traces behind the result, for WriteCheckReport (null when it failed to run).
  std::shared_ptr<const struct CheckDetails> details;

  bool passed() const { return status == RunStatus::kOk; }
};

struct CheckOptions {
  /// Profiles to check; empty = the scene's list ("default" when it names none).
  std::vector<std::string> precisions;
};

/// Cross-checks the scene at `path` in each profile, on `device` (or one ps1x creates).
/// A scene that cannot be loaded gives one result with its diagnostics.
PS1X_API std::vector<CheckResult> CheckScene(const std::string& path,
                                             const CheckOptions& options = {},
                                             Device* device = nullptr) noexcept;
/// Cross-checks a loaded scene.
PS1X_API std::vector<CheckResult> CheckScene(const Scene& scene, const CheckOptions& options = {},
                                             Device* device = nullptr) noexcept;

struct ReportOptions {
  bool replace = false;  ///< replace a folder that holds an earlier report (else refused)
};

/// "" when `folder` can receive a report (absent, empty, or an earlier report with
/// `replace`), else the sentence that refuses it. WriteCheckReport checks again.
PS1X_API std::string CheckReportFolder(const std::string& folder,
                                       const ReportOptions& options = {}) noexcept;

/// Writes the reference, GPU and difference images of each result and an index.html into
/// `folder`, which appears complete or not at all. Returns "" or the sentence that says why not.
PS1X_API std::string WriteCheckReport(const std::string& folder,
                                      const std::vector<CheckResult>& results,
                                      const ReportOptions& options = {}) noexcept;

/// How WriteFrameImage writes alpha: as a grey image beside the colour (IMAGE.alpha.EXT, the
/// colour then opaque), or kept in one RGBA image.
enum class AlphaImage : uint8_t { kSeparate, kKeep };

/// Writes frame.rgba8 to `path`, the format from its extension (.png, .tga, .exr, ...), each
/// file atomically. Returns "" or the sentence that says why not.
PS1X_API std::string WriteFrameImage(const std::string& path, const Frame& frame,
                                     AlphaImage alpha = AlphaImage::kSeparate) noexcept;

}  // namespace ps1x
