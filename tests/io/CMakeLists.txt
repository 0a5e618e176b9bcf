urbanmvs_add_test(io_formats_test SOURCES image_io_test.cc
  DEPS urbanmvs::io PNG::PNG JPEG::JPEG)
