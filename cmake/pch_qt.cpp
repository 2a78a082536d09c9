// The owner of the Qt targets' precompiled header (cmake/PrecompiledHeaders.cmake): CMake
// makes the header while building this empty file, and the other targets reuse it.
