// The target that owns the tests' precompiled header (tests/CMakeLists.txt); the tests reuse it.
int main() { return 0; }
