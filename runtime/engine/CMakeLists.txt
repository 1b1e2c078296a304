# csl_runtime_engine: the Publisher cycle over the pure core, with the RPL folder, the
# SQLite journal (recovery by replay), clocks, atomic outputs, folder locks and the
# scripted TestCcs. SQLite and nlohmann_json stay private to it.
csl_library(csl_runtime_engine
  SOURCES
    atomic_file.cpp
    clock.cpp
    content_hash.cpp
    core_records.cpp
    cycle_timer.cpp
    document_source.cpp
    engine.cpp
    engine_open.cpp
    file_lock.cpp
    journal.cpp
    output_write_thread.cpp
    outputs.cpp
    patch_intake.cpp
    progress.cpp
    recovery.cpp
    report_codec.cpp
    rpl_folder.cpp
    signal_folder.cpp
    signal_json.cpp
    sqlite_db.cpp
    test_ccs.cpp
    test_ccs_script.cpp
    timed_patches.cpp
  PUBLIC_DEPS csl_runtime_core csl_ir csl_support
    csl_frontend  # EngineConfig holds the input limits (frontend::ReadOptions)
  PRIVATE_DEPS csl_frontend_xml SQLite::SQLite3 nlohmann_json::nlohmann_json
               fmt::fmt)
