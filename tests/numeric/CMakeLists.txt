ps1x_add_test(ps1x_numeric_test SOURCES numeric_model_test.cc semantics_test.cc
                   quantize_exhaustive_test.cc value_analysis_test.cc
                   code_domain_test.cc
              LIBS ps1x_semantics ps1x_interp)
ps1x_no_fp_contract(ps1x_numeric_test)
