// MakePassThroughVertexShader(): the vertex interface of a compiled fragment shader for a set
// of Direct3D 8 vertex outputs, and a GLSL 450 / SPIR-V vertex shader implementing it.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "backend/spirv/compiler.h"
#include "ps1x/ps1x_compile.h"
#include "runtime/api/internal.h"

namespace ps1x {
namespace {

constexpr const char* kVertexCode = "E5008";

// The fixed attribute locations: position 0, diffuse 1, specular 2, texcoord k at 3 + k.
constexpr uint32_t kPositionLocation = 0;
constexpr uint32_t kDiffuseLocation = 1;
constexpr uint32_t kSpecularLocation = 2;
constexpr uint32_t kTexcoordLocation = 3;

const char* VectorType(uint8_t components) {
  switch (components) {
    case 1:
      return "float";
    case 2:
      return "vec2";
    case 3:
      return "vec3";
    default:
      return "vec4";
  }
}

std::string Vec4Text(const Float4& v) {
  auto f = [](float x) {
    // Only 0 and 1 occur (Direct3D's defaults).
    return x == 0 ? std::string("0.0") : std::string("1.0");
  };
  return "vec4(" + f(v[0]) + ", " + f(v[1]) + ", " + f(v[2]) + ", " + f(v[3]) + ")";
}

// `name` (an attribute of `components`) widened to a vec4 with (y, z, w) defaults (0, 0, 1),
// as Direct3D expands a FLOAT1..FLOAT3 coordinate.
std::string Widened(const std::string& name, uint8_t components) {
  switch (components) {
    case 1:
      return "vec4(" + name + ", 0.0, 0.0, 1.0)";
    case 2:
      return "vec4(" + name + ", 0.0, 1.0)";
    case 3:
      return "vec4(" + name + ", 1.0)";
    default:
      return name;
  }
}

VertexInterface Failed(std::string sentence, const char* code = kVertexCode) {
  VertexInterface v;
  v.code = code;
  v.error = std::move(sentence);
  return v;
}

VertexInterface Make(const Reflection& fragment, const VertexOutputs& outputs,
                     const VertexShaderOptions& options) {
  for (int k = 0; k < kNumTexcoords; ++k)
    if (outputs.texcoord_components[size_t(k)] > 4)
      return Failed("texcoord_components[" + std::to_string(k) + "] is " +
                    std::to_string(outputs.texcoord_components[size_t(k)]) +
                    ", but a texture-coordinate set has 1 to 4 components (0: not produced)");
  for (const InputInfo& in : fragment.inputs) {
    if (in.kind != InputInfo::Kind::kColor || in.flat == outputs.flat_shading) continue;
    return Failed(
        outputs.flat_shading
            ? "the vertex outputs use flat shading but the fragment shader interpolates " +
                  in.name + "; compile it with ResourceLayout::flat_colors"
            : "the fragment shader reads " + in.name +
                  " flat but the vertex outputs use Gouraud shading; compile it "
                  "without ResourceLayout::flat_colors");
  }

  VertexInterface v;
  v.attributes.push_back({"position", kPositionLocation, 4});
  std::string body = "  gl_Position = ps1x_position;\n";
  std::string outs;
  for (const InputInfo& in : fragment.inputs) {
    if (in.index < 0 ||
        in.index >= (in.kind == InputInfo::Kind::kColor ? kNumColors : kNumTexcoords))
      return Failed("the reflection lists an input " + in.name + " that does not exist");
    VertexVarying var;
    var.name = in.name;
    var.location = in.location;
    var.components = 4;
    var.flat = in.flat;
    const std::string out = "ps1x_out_" + in.name;
    outs += "layout(location = " + std::to_string(in.location) + ") " + (in.flat ? "flat " : "") +
            "out vec4 " + out + ";\n";
    std::string attribute;
    uint8_t components = 4;
    uint32_t location = 0;
    if (in.kind == InputInfo::Kind::kColor) {
      const bool produced = in.index == 0 ? outputs.diffuse : outputs.specular;
      if (produced) {
        attribute = in.index == 0 ? "diffuse" : "specular";
        location = in.index == 0 ? kDiffuseLocation : kSpecularLocation;
      } else {
        var.value = in.index == 0 ? Float4{1, 1, 1, 1} : Float4{0, 0, 0, 0};
      }
    } else if (uint8_t n = outputs.texcoord_components[size_t(in.index)]; n != 0) {
      attribute = "texcoord" + std::to_string(in.index);
      location = kTexcoordLocation + uint32_t(in.index);
      components = n;
    }
    if (attribute.empty()) {
      body += "  " + out + " = " + Vec4Text(var.value) + ";  // not produced: the default\n";
    } else {
      var.attribute = int(v.attributes.size());
      var.value = {0, 0, 0, 0};
      v.attributes.push_back({attribute, location, components});
      const std::string a = "ps1x_" + attribute;
      body += "  " + out + " = " +
              (in.kind == InputInfo::Kind::kColor ? "clamp(" + a + ", 0.0, 1.0)"
                                                  : Widened(a, components)) +
              ";\n";
    }
    v.varyings.push_back(std::move(var));
  }
  // The attributes in ascending location (colours come before coordinates already, as the
  // reflection lists v# before t#; sort for inputs listed otherwise).
  std::string ins;
  std::vector<VertexAttribute> sorted = v.attributes;
  std::stable_sort(
      sorted.begin(), sorted.end(),
      [](const VertexAttribute& a, const VertexAttribute& b) { return a.location < b.location; });
  for (VertexVarying& var : v.varyings)
    if (var.attribute >= 0)
      for (size_t i = 0; i < sorted.size(); ++i)
        if (sorted[i].location == v.attributes[size_t(var.attribute)].location)
          var.attribute = int(i);
  v.attributes = std::move(sorted);
  for (const VertexAttribute& a : v.attributes)
    ins += "layout(location = " + std::to_string(a.location) + ") in " + VectorType(a.components) +
           " ps1x_" + a.name + ";\n";

  v.glsl =
      "#version 450\n"
      "// Pass-through vertex shader generated by ps1x: the position is in Vulkan clip\n"
      "// space; colours are saturated per vertex, as Direct3D does before iterating them.\n" +
      ins + outs + "\nvoid main() {\n" + body + "}\n";
  if (options.emit_spirv) {
    spirv::CompileOptions spirv_options;
    spirv_options.validate = options.validate_spirv;
    spirv_options.stage = spirv::Stage::kVertex;
    auto words = spirv::Compile(v.glsl, spirv_options);
    if (!words)
      return Failed("internal error: the vertex shader did not compile: " + words.error().message,
                    "E5006");
    v.spirv = std::move(*words);
  }
  return v;
}

}  // namespace

VertexInterface MakePassThroughVertexShader(const Reflection& fragment,
                                            const VertexOutputs& outputs,
                                            const VertexShaderOptions& options) noexcept {
  return api::Guard([] { return std::string("making a vertex shader"); },
                    [&] { return Make(fragment, outputs, options); },
                    [](api::Failure f) { return Failed(std::move(f.sentence), "E5006"); },
                    [] {
                      VertexInterface v;
                      v.code = "E5005";
                      v.error = "out of memory";  // short enough to need no allocation
                      return v;
                    });
}

}  // namespace ps1x
