# The catalog stage: libraries, manifests, the tree cache, the worker pool.
dyncomic_test_suite(catalog
  SOURCES library_test.cpp catalog_motion_test.cpp
  LIBS dyncomic::catalog dyncomic_test_motion)
