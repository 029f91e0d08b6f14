# CPack packaging (filled in by the foundation work).
