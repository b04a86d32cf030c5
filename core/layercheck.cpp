// The layer check of core/CMakeLists.txt: a program that links all of one folder's objects with only the folders
// that folder uses. It does nothing; that it links is the check.

int main() { return 0; }
