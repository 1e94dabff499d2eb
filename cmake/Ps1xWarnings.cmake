# ps1x_target_warnings(TARGET): the project's warning set, -Werror when PS1X_WERROR is on.
function(ps1x_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor
                                           -Wimplicit-fallthrough)
  if(PS1X_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# ps1x_no_fp_contract(TARGET): the interpreter and everything that must reproduce the
# generated GLSL bit for bit are compiled without floating-point contraction (no FMA).
function(ps1x_no_fp_contract target)
  target_compile_options(${target} PRIVATE -ffp-contract=off)
endfunction()
