# Cross-library and multi-process tests (library unit tests live beside each library).
