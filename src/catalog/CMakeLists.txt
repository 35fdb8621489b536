# The catalog stage: a motion library (files, folders, a manifest CSV) made
# into one book, a motion per row (§6.1), its trees built on a pool of
# threads and kept in a cache on disk. libxxhash (the cache key) and libcsv
# (the manifest) are linked by name, so the installed package needs no
# module of theirs.
find_path(DYNCOMIC_XXHASH_INCLUDE xxhash.h REQUIRED)
find_path(DYNCOMIC_LIBCSV_INCLUDE csv.h REQUIRED)
find_library(DYNCOMIC_XXHASH_LIBRARY xxhash REQUIRED)
find_library(DYNCOMIC_LIBCSV_LIBRARY csv REQUIRED)
find_package(Threads REQUIRED)
dyncomic_stage(catalog
  SOURCES catalog_book.cpp catalog_motion.cpp library.cpp tree_cache.cpp
  DEPENDS dyncomic::document
  PRIVATE_LIBS xxhash csv Threads::Threads
  HEADER_LIBS nlohmann_json::nlohmann_json)
