# The power-function toolkit: fit, multiplier tables, emitted shaders (parsed, validated and
# run on the reference interpreter) and the `ps1x pow` command line.
ps1x_add_test(ps1x_pow_test
  SOURCES fit_test.cc range_test.cc emit_test.cc optimize_test.cc
  LIBS ps1x_pow ps1x_pow_optimize ps1x_frontend ps1x_interp ps1x_semantics)
ps1x_add_test(ps1x_pow_cli_test
  SOURCES pow_cmd_test.cc ${PROJECT_SOURCE_DIR}/runtime/cli/pow_cmd.cc
          ${PROJECT_SOURCE_DIR}/runtime/cli/output.cc
  LIBS ps1x::ps1x ps1x_io ps1x_scene CLI11::CLI11 nlohmann_json::nlohmann_json)
