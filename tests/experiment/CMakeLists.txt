csl_test(experiment_tests SOURCES workload_test.cpp quality_test.cpp experiment_test.cpp
         DEPS csl_experiment csl_driver_cslexp LibXml2::LibXml2)
