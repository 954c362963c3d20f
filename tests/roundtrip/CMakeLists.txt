# Round trips (parse -> print -> parse) over every .gdl file in the repository.
gdl_add_test(NAME roundtrip_tests SOURCES roundtrip_test.cpp
  LIBS gdl_parser gdl_imageio LABELS parser roundtrip TIMEOUT 300)
