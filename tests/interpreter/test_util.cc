#include "tests/interpreter/test_util.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "frontend/frontend.h"

namespace ps1x::interp::testing {

ir::Program Compile(std::string_view text) {
  SourceFile file("test.psh", std::string(text));
  FrontendOptions options;
  options.skip_validation = true;
  FrontendResult result = CompileText(file, options);
  if (!result.program) {
    ADD_FAILURE() << "parse failed:\n" << text;
    return {};
  }
  return *result.program;
}

NumericModel Model(std::string_view spec, const ir::Program& program) {
  auto model = ResolveNumericModel(spec, program.version.code());
  if (!model) {
    ADD_FAILURE() << "bad precision " << spec << ": " << model.error().message;
    return {};
  }
  return *model;
}

Trace RunPixel(std::string_view text, std::string_view precision, Inputs inputs) {
  ir::Program program = Compile(text);
  NumericModel model = Model(precision, program);
  inputs.width = inputs.height = 1;
  Trace trace;
  std::string err = TracePixel(program, model, inputs, 0, 0, &trace);
  EXPECT_EQ(err, "");
  Output out;
  err = Run(program, model, inputs, &out);
  EXPECT_EQ(err, "");
  if (out.color.size() == 1) {
    for (int ch = 0; ch < 4; ++ch) {
      EXPECT_EQ(std::bit_cast<uint32_t>(out.color[0][ch]), std::bit_cast<uint32_t>(trace.color[ch]))
          << "Run and TracePixel disagree in channel " << ch;
    }
    EXPECT_EQ(out.rgba8[0], trace.rgba8);
    EXPECT_EQ(out.discarded[0] != 0, trace.discarded);
    if (out.depth_written) {
      EXPECT_EQ(out.depth[0], trace.depth);
    }
  } else {
    ADD_FAILURE() << "Run produced no pixel";
  }
  return trace;
}

std::shared_ptr<const Texture> Solid(Float4 value) {
  auto t = MakeFloatTexture(TextureType::k2d, 1, 1, 1, {value});
  EXPECT_TRUE(t.has_value());
  return std::make_shared<const Texture>(*t);
}

std::shared_ptr<const Texture> Grid(int n) {
  std::vector<double> codes;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) codes.insert(codes.end(), {x * 64.0, y * 64.0, 0, 255});
  auto t = MakeTexture(TextureType::k2d, n, n, 1, TexelFormat::kRgba8, codes);
  EXPECT_TRUE(t.has_value());
  return std::make_shared<const Texture>(*t);
}

}  // namespace ps1x::interp::testing
