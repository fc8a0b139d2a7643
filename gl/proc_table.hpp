// OSMesaGetProcAddress's table: every GL entry point the library exports, by name.
#pragma once

namespace tailor::gl {

// The entry point named `name`, or null (the table is generated: gl/make_stubs.cmake).
void* proc_address(const char* name);

}  // namespace tailor::gl
