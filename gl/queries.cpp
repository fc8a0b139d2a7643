// glEnable's capabilities and glGet's table of state.
#include "gl/queries.hpp"

namespace tailor::gl {

bool* capability(gl_state& s, GLenum cap) {
  auto& e = s.enabled;
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + host::max_lights) return &e.light[cap - GL_LIGHT0];
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + 6) return &e.clip_plane[cap - GL_CLIP_PLANE0];
  switch (cap) {
    case GL_DEPTH_TEST: return &e.depth_test;
    case GL_CULL_FACE: return &e.cull_face;
    case GL_LIGHTING: return &e.lighting;
    case GL_NORMALIZE: return &e.normalize;
    case GL_RESCALE_NORMAL: return &e.rescale_normal;
    case GL_TEXTURE_1D: return &e.texture_1d;
    case GL_TEXTURE_2D: return &e.texture_2d;
    case GL_SCISSOR_TEST: return &e.scissor_test;
    case GL_COLOR_MATERIAL: return &e.colour_material;
    case GL_BLEND: return &e.blend;
    case GL_ALPHA_TEST: return &e.alpha_test;
    case GL_FOG: return &e.fog;
    case GL_POLYGON_OFFSET_FILL: return &e.polygon_offset_fill;
    case GL_DITHER: return &e.dither;
    case GL_LINE_SMOOTH: return &e.line_smooth;
    case GL_POINT_SMOOTH: return &e.point_smooth;
    case GL_POLYGON_SMOOTH: return &e.polygon_smooth;
    case GL_STENCIL_TEST: return &e.stencil_test;
    default: return nullptr;
  }
}

namespace {

void push_matrix(std::vector<double>& v, const glm::dmat4& m) {
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) v.push_back(m[col][row]);
  }
}

void push4(std::vector<double>& v, const glm::dvec4& x) { v.insert(v.end(), {x.x, x.y, x.z, x.w}); }

void push_array(std::vector<double>& v, GLenum pname, const array_pointer& a, GLenum size, GLenum type, GLenum stride) {
  if (pname == size) v.push_back(a.size);
  else if (pname == type) v.push_back(a.type);
  else if (pname == stride) v.push_back(a.stride);
}

}  // namespace

bool state_values(context& c, GLenum pname, std::vector<double>& v, bool& colour) {
  auto& s = c.s;
  colour = false;
  v.clear();
  if (bool* flag = capability(s, pname)) {
    v.push_back(*flag);
    return true;
  }
  switch (pname) {
    case GL_VIEWPORT: v.insert(v.end(), s.viewport.begin(), s.viewport.end()); break;
    case GL_SCISSOR_BOX: v.insert(v.end(), s.scissor.begin(), s.scissor.end()); break;
    case GL_COLOR_CLEAR_VALUE: push4(v, s.clear_colour), colour = true; break;
    case GL_DEPTH_CLEAR_VALUE: v.push_back(s.clear_depth); break;
    case GL_DEPTH_FUNC: v.push_back(s.depth_func); break;
    case GL_DEPTH_WRITEMASK: v.push_back(s.depth_mask); break;
    case GL_COLOR_WRITEMASK: v.insert(v.end(), s.colour_mask.begin(), s.colour_mask.end()); break;
    case GL_DEPTH_RANGE: v.insert(v.end(), {s.depth_near, s.depth_far}); break;
    case GL_MATRIX_MODE: v.push_back(s.matrix_mode); break;
    case GL_MODELVIEW_MATRIX: push_matrix(v, s.modelview.top()); break;
    case GL_PROJECTION_MATRIX: push_matrix(v, s.projection.top()); break;
    case GL_TEXTURE_MATRIX: push_matrix(v, s.texture.top()); break;
    case GL_MODELVIEW_STACK_DEPTH: v.push_back(static_cast<double>(s.modelview.m.size())); break;
    case GL_PROJECTION_STACK_DEPTH: v.push_back(static_cast<double>(s.projection.m.size())); break;
    case GL_TEXTURE_STACK_DEPTH: v.push_back(static_cast<double>(s.texture.m.size())); break;
    case GL_MAX_MODELVIEW_STACK_DEPTH: v.push_back(static_cast<double>(s.modelview.limit)); break;
    case GL_MAX_PROJECTION_STACK_DEPTH: v.push_back(static_cast<double>(s.projection.limit)); break;
    case GL_MAX_TEXTURE_STACK_DEPTH: v.push_back(static_cast<double>(s.texture.limit)); break;
    case GL_CURRENT_COLOR: push4(v, s.colour), colour = true; break;
    case GL_CURRENT_NORMAL: v.insert(v.end(), {s.normal.x, s.normal.y, s.normal.z}); break;
    case GL_CURRENT_TEXTURE_COORDS: push4(v, s.texcoord); break;
    case GL_SHADE_MODEL: v.push_back(s.shade_model); break;
    case GL_FRONT_FACE: v.push_back(s.front_face); break;
    case GL_CULL_FACE_MODE: v.push_back(s.cull_face); break;
    case GL_POLYGON_MODE: v.insert(v.end(), {double(s.polygon_mode_front), double(s.polygon_mode_back)}); break;
    case GL_LINE_WIDTH: v.push_back(s.line_width); break;
    case GL_POINT_SIZE: v.push_back(s.point_size); break;
    case GL_LINE_WIDTH_RANGE:
    case GL_POINT_SIZE_RANGE: v.insert(v.end(), {1.0, 64.0}); break;
    case GL_LINE_WIDTH_GRANULARITY:
    case GL_POINT_SIZE_GRANULARITY: v.push_back(1); break;
    case GL_MAX_LIGHTS: v.push_back(host::max_lights); break;
    case GL_MAX_CLIP_PLANES: v.push_back(6); break;
    case GL_MAX_TEXTURE_SIZE: v.push_back(1024); break;
    case GL_MAX_VIEWPORT_DIMS: v.insert(v.end(), {double(c.board->configuration().width), double(c.board->configuration().height)}); break;
    case GL_MAX_LIST_NESTING: v.push_back(64); break;
    case GL_MAX_NAME_STACK_DEPTH: v.push_back(64); break;
    case GL_MAX_ATTRIB_STACK_DEPTH: v.push_back(16); break;
    case GL_MAX_EVAL_ORDER: v.push_back(8); break;
    case GL_SUBPIXEL_BITS: v.push_back(c.board->configuration().subpixel_bits); break;
    case GL_TEXTURE_BINDING_1D: v.push_back(s.bound_1d); break;
    case GL_TEXTURE_BINDING_2D: v.push_back(s.bound_2d); break;
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS: v.push_back(c.board->configuration().channel_bits); break;
    case GL_ALPHA_BITS:
    case GL_STENCIL_BITS:
    case GL_INDEX_BITS:
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS: v.push_back(0); break;
    case GL_DEPTH_BITS: v.push_back(c.depth_bits > 0 ? 16 : 0); break;
    case GL_RGBA_MODE:
    case GL_DOUBLEBUFFER: v.push_back(pname == GL_RGBA_MODE); break;
    case GL_LIGHT_MODEL_AMBIENT: push4(v, s.light_model_ambient), colour = true; break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: v.push_back(s.local_viewer); break;
    case GL_LIGHT_MODEL_TWO_SIDE: v.push_back(s.two_sided); break;
    case GL_COLOR_MATERIAL_FACE: v.push_back(s.colour_material_face); break;
    case GL_COLOR_MATERIAL_PARAMETER: v.push_back(s.colour_material_mode); break;
    case GL_PACK_ALIGNMENT: v.push_back(s.pack_alignment); break;
    case GL_UNPACK_ALIGNMENT: v.push_back(s.unpack_alignment); break;
    case GL_PACK_ROW_LENGTH: v.push_back(s.pack_row_length); break;
    case GL_UNPACK_ROW_LENGTH: v.push_back(s.unpack_row_length); break;
    case GL_RENDER_MODE: v.push_back(s.render_mode); break;
    case GL_LIST_BASE: v.push_back(c.list_base); break;
    case GL_LIST_INDEX: v.push_back(c.compiling); break;
    case GL_LIST_MODE: v.push_back(c.compiling == 0 ? 0 : c.execute_while_compiling ? GL_COMPILE_AND_EXECUTE : GL_COMPILE); break;
    case GL_NAME_STACK_DEPTH: v.push_back(static_cast<double>(c.name_stack.size())); break;
    case GL_POLYGON_OFFSET_FACTOR: v.push_back(s.polygon_offset_factor); break;
    case GL_POLYGON_OFFSET_UNITS: v.push_back(s.polygon_offset_units); break;
    case GL_BLEND_SRC: v.push_back(s.blend_src); break;
    case GL_BLEND_DST: v.push_back(s.blend_dst); break;
    case GL_ALPHA_TEST_FUNC: v.push_back(s.alpha_func); break;
    case GL_ALPHA_TEST_REF: v.push_back(s.alpha_ref), colour = true; break;
    case GL_FOG_MODE: v.push_back(s.fog_mode); break;
    case GL_FOG_DENSITY: v.push_back(s.fog_density); break;
    case GL_FOG_START: v.push_back(s.fog_start); break;
    case GL_FOG_END: v.push_back(s.fog_end); break;
    case GL_FOG_COLOR: push4(v, s.fog_colour), colour = true; break;
    case GL_VERTEX_ARRAY: v.push_back(s.arrays.vertex.enabled); break;
    case GL_NORMAL_ARRAY: v.push_back(s.arrays.normal.enabled); break;
    case GL_COLOR_ARRAY: v.push_back(s.arrays.colour.enabled); break;
    case GL_TEXTURE_COORD_ARRAY: v.push_back(s.arrays.texcoord.enabled); break;
    case GL_VERTEX_ARRAY_SIZE:
    case GL_VERTEX_ARRAY_TYPE:
    case GL_VERTEX_ARRAY_STRIDE: push_array(v, pname, s.arrays.vertex, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE); break;
    case GL_NORMAL_ARRAY_TYPE:
    case GL_NORMAL_ARRAY_STRIDE: push_array(v, pname, s.arrays.normal, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE); break;
    case GL_COLOR_ARRAY_SIZE:
    case GL_COLOR_ARRAY_TYPE:
    case GL_COLOR_ARRAY_STRIDE: push_array(v, pname, s.arrays.colour, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE); break;
    case GL_TEXTURE_COORD_ARRAY_SIZE:
    case GL_TEXTURE_COORD_ARRAY_TYPE:
    case GL_TEXTURE_COORD_ARRAY_STRIDE:
      push_array(v, pname, s.arrays.texcoord, GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE);
      break;
    default: return false;
  }
  return true;
}

}  // namespace tailor::gl
