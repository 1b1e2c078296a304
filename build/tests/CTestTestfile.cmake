# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("analysis")
subdirs("experiment")
subdirs("frontend_text")
subdirs("frontend_xml")
subdirs("golden")
subdirs("ir")
subdirs("roundtrip")
subdirs("runtime_core")
subdirs("runtime_engine")
subdirs("sim_ccs")
subdirs("sim_fleet")
subdirs("sim_geometry")
subdirs("sim_scenarios")
