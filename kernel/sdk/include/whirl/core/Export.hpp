#pragma once
/// @file Export.hpp
/// Symbol visibility for the kernel's public classes. Everything is built with
/// -fvisibility=hidden; interfaces, errors and the registry are exported so that their
/// typeinfo and vtables are unique across the kernel and every plugin (catch and
/// dynamic_cast work across shared objects).
#define WHIRL_API __attribute__((visibility("default")))
