crackle_add_test(test_seismicity
  test_kde.cpp test_bvalue.cpp test_dvalue.cpp test_catalog.cpp)
