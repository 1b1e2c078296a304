# CMake generated Testfile for 
# Source directory: /work/main
# Build directory: /work/main/build
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("support")
subdirs("ir")
subdirs("grammar")
subdirs("frontend")
subdirs("runtime")
subdirs("analysis")
subdirs("sim")
subdirs("experiment")
subdirs("driver")
subdirs("tools")
subdirs("tests")
subdirs("bench")
subdirs("fuzz")
