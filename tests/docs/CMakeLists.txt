# The repository's citations resolve inside a clone: every cited entry of
# docs/reference/gmr27-sources.md and every cited heading of docs/*.md exists, every device file
# names its sources there, and no text names an absolute path of a machine.
tempus_gtest(docs_citation_tests SOURCES citations_test.cpp LABELS docs)
