# `ps1x fuzz`: the generator, the metamorphic variants and the reducer on the reference
# interpreter, then (with a Vulkan device) a short campaign and the reduction of an injected
# writer bug, and the CI campaign of 300 programs through the command line.
ps1x_add_test(fuzz_generator_test SOURCES generator_test.cc metamorphic_test.cc
              LIBS ps1x_fuzz ps1x_scene)
ps1x_no_fp_contract(fuzz_generator_test)
ps1x_add_test(fuzz_device_test SOURCES device_test.cc
              LIBS ps1x_fuzz ps1x_compare_vulkan ps1x_vulkan_scene)
ps1x_add_test(fuzz_commands_test SOURCES commands_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(fuzz_commands_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(fuzz_commands_test ps1x)
# The CI campaign on lavapipe: 300 programs in the four profiles (docs/fuzz.md); the
# metamorphic variants are tested above and in longer runs. The sanitizer build, which runs
# the same code several times slower, takes the first 40 programs of the same seed.
if(PS1X_SANITIZE)
  set(PS1X_FUZZ_CAMPAIGN_COUNT 40)
else()
  set(PS1X_FUZZ_CAMPAIGN_COUNT 300)
endif()
add_test(NAME fuzz_campaign
         COMMAND ps1x fuzz --count ${PS1X_FUZZ_CAMPAIGN_COUNT} --seed 2026
                 --precision fixed8,fixed12,clamp,float --variants 0 --jobs 2 --quiet)
set_tests_properties(fuzz_campaign PROPERTIES TIMEOUT 1200)
