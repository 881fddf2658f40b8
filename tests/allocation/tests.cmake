# allocation tests: target_sources(rbso_unit_tests PRIVATE ...) with paths relative to tests/
