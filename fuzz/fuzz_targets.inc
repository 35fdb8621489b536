// The fuzz targets, one line each (fuzz/CMakeLists.txt and the replay
// driver expand this list).
DYNCOMIC_FUZZ_TARGET(bvh)
DYNCOMIC_FUZZ_TARGET(npy)
DYNCOMIC_FUZZ_TARGET(npz)
DYNCOMIC_FUZZ_TARGET(poses_json)
DYNCOMIC_FUZZ_TARGET(skeleton_json)
DYNCOMIC_FUZZ_TARGET(assimp)
DYNCOMIC_FUZZ_TARGET(layout)
DYNCOMIC_FUZZ_TARGET(template)
DYNCOMIC_FUZZ_TARGET(length)
DYNCOMIC_FUZZ_TARGET(comic)
