// The GL vertex pipeline on the host, in floating point as the paper's geometry subsystem:
// per-vertex transform and lighting, primitive assembly, clipping, the perspective divide and
// the viewport, down to the driver's window triangles (docs/gl.md, "Rasterisation rules").
#pragma once

#include "gl/context.hpp"

namespace tailor::gl {

// At glBegin: the lights and the normal matrix every vertex of the primitive uses.
void begin_primitive(context& c);

// A vertex at object position `object` with the context's current attributes.
pipeline_vertex process_vertex(context& c, const glm::dvec4& object);

// GL_COLOR_MATERIAL: the current colour into the material's chosen parameters (when enabled).
void apply_colour_material(context& c);

// The primitive glBegin started, from its vertices, at glEnd.
void end_primitive(context& c);

// A filled triangle; `provoking` is the vertex whose colour a flat-shaded triangle takes.
void draw_triangle(context& c, const pipeline_vertex& a, const pipeline_vertex& b, const pipeline_vertex& d,
                   const pipeline_vertex& provoking);
void draw_line(context& c, const pipeline_vertex& a, const pipeline_vertex& b);
void draw_point(context& c, const pipeline_vertex& a);

}  // namespace tailor::gl
