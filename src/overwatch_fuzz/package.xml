<?xml version="1.0"?>
<package format="3">
  <name>overwatch_fuzz</name>
  <version>0.1.0</version>
  <description>libFuzzer targets for overwatch's decoders (inter-robot messages, arenas and
    options, the world IPC, MCAP), their minimised corpora, and CTest replays of the corpora
    under ASan+UBSan. Built only with clang, in its own build tree (docs/fuzzing.md); with any
    other compiler the package configures to nothing.</description>
  <maintainer email="dev@overwatch.invalid">overwatch developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>overwatch_cmake</build_depend>
  <build_depend>clang</build_depend>
  <build_depend>libopencv-dev</build_depend>
  <build_depend>eigen</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <build_depend>zlib</build_depend>
  <export><build_type>cmake</build_type></export>
</package>
