// The tests' precompiled header is built in this target (tests/CMakeLists.txt); the file
// itself has nothing to compile.
