# The models (models/aquarobot, models/terrain) and the assembly library.
gdl_add_test(NAME models_test
  SOURCES model_files_test.cpp feature_coverage_test.cpp model_support.cpp
  LIBS gdl_parser gdl_imageio
  LABELS models TIMEOUT 120)
gdl_add_test(NAME assembly_test
  SOURCES assembly_reader_test.cpp model_support.cpp
  LIBS gdl_assembly gdl_imageio
  LABELS models assembly TIMEOUT 120)
