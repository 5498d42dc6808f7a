// See field_pass.hpp. Notes from llvmpipe (../shared/reference/rendering-and-io-facts.md): a
// core profile needs a bound vertex array even for attribute-less draws; single-channel
// textures need GL_UNPACK_ALIGNMENT 1; textures without mipmaps must use a non-mipmap
// minification filter or texelFetch reads zeros; the colour buffer is bottom-up. The pass draws
// the picture upside down (framebuffer row r holds image row r, counted from the top), so that
// glReadPixels writes the top-down Image directly: no flip, no second copy of the frame.
#include "render/gl/field_pass.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/region_colours.hpp"

namespace blast::render {
namespace {

constexpr const char* k_vertex_shader = R"(#version 330 core
// One triangle covering the viewport: (-1,-1), (3,-1), (-1,3).
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

// Compiled once per combination of the three switches below (LOG_SCALE, SHOW_REGIONS,
// SHOW_PARTICLES), each a #define in front of this text: llvmpipe runs both sides of a branch
// even when its condition is a uniform, so a switch tested at run time costs every pixel its
// code (the log scale's log(), the region fetch) whether it is on or not.
constexpr const char* k_fragment_shader = R"(
uniform sampler2D field_cells;     // unit 0: R32F [ny][nx]
uniform usampler2D cell_regions;   // unit 1: R8UI [ny][nx]
uniform sampler2D colour_table;    // unit 2: RGBA8 256 x 1
uniform sampler2D particle_layer;  // unit 3: RGBA8 premultiplied, plot-sized
uniform vec2 plot_origin;          // the plot's lower-left corner, pixels from the image's bottom
uniform float image_height;        // framebuffer row r shows image row r from the top
uniform vec2 cell_scale;
uniform vec2 cell_offset;
uniform ivec2 cell_count;
uniform vec2 value_range;          // low, high; log10 of them on a log scale
uniform vec4 outside_colour;
uniform vec4 invalid_colour;
uniform vec4 active_tint;          // rgb and opacity
uniform vec4 boundary_tint;
out vec4 colour;

void main() {
  // Pixel centre, from the plot's lower-left corner (y up).
  vec2 p = vec2(gl_FragCoord.x, image_height - gl_FragCoord.y) - plot_origin;
  ivec2 cell = ivec2(floor(p * cell_scale + cell_offset));
  vec3 rgb;
  if (any(lessThan(cell, ivec2(0))) || any(greaterThanEqual(cell, cell_count))) {
    rgb = outside_colour.rgb;
  } else {
    float v = texelFetch(field_cells, cell, 0).r;
    bool valid = !isnan(v) && !isinf(v);
#if LOG_SCALE
    // Zero and negative values are below any log range: lowest colour.
    float x = v > 0.0 ? log(v) * 0.43429448190325176 : value_range.x - 1.0;
#else
    float x = v;
#endif
    if (valid) {
      float t = (x - value_range.x) / (value_range.y - value_range.x);
      int k = int(clamp(t, 0.0, 1.0) * 255.0 + 0.5);
      rgb = texelFetch(colour_table, ivec2(k, 0), 0).rgb;
    } else {
      rgb = invalid_colour.rgb;
    }
#if SHOW_REGIONS
    uint r = texelFetch(cell_regions, cell, 0).r;
    if (r == 1u) rgb = mix(rgb, boundary_tint.rgb, boundary_tint.a);
    if (r == 2u) rgb = mix(rgb, active_tint.rgb, active_tint.a);
#endif
  }
#if SHOW_PARTICLES
  vec4 q = texelFetch(particle_layer, ivec2(p), 0);
  rgb = q.rgb + rgb * (1.0 - q.a);
#endif
  colour = vec4(rgb, 1.0);
}
)";

/// The fragment shader of one variant (a FieldPass::Variant bit set).
std::string fragment_shader(unsigned variant) {
  auto define = [](const char* name, bool on) {
    return std::string("#define ") + name + (on ? " 1\n" : " 0\n");
  };
  return "#version 330 core\n" + define("LOG_SCALE", (variant & 1u) != 0) +
         define("SHOW_REGIONS", (variant & 2u) != 0) +
         define("SHOW_PARTICLES", (variant & 4u) != 0) + k_fragment_shader;
}

void set_colour(const GlApi& gl, GLint location, Rgba c, float alpha = 1.0f) {
  gl.Uniform4f(location, c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, alpha);
}

}  // namespace

FieldPass::FieldPass(GlContext& context)
    : context_(context),
      vertex_array_(context.gl()),
      framebuffer_(context.gl()),
      cells_(context.gl()),
      regions_(context.gl()),
      colour_table_(context.gl()),
      particles_(context.gl()) {}

FieldPass::~FieldPass() = default;

void FieldPass::draw(const FieldPassInput& in, Image& image) {
  context_.make_current();
  const GlApi& gl = context_.gl();
  const int width = in.image_width, height = in.image_height;
  framebuffer_.bind(width, height);

  // Textures: the field, the region flags, the colour table, the particles.
  const float no_cell = 0.0f;
  const bool with_cells = in.cells && in.nx > 0 && in.ny > 0;
  if (with_cells) {
    cells_.upload(0, GL_R32F, in.nx, in.ny, GL_RED, GL_FLOAT, in.cells);
  } else {
    cells_.upload(0, GL_R32F, 1, 1, GL_RED, GL_FLOAT, &no_cell);
  }
  const std::uint8_t no_region = 0;
  if (in.regions && with_cells) {
    regions_.upload(1, GL_R8UI, in.nx, in.ny, GL_RED_INTEGER, GL_UNSIGNED_BYTE, in.regions);
  } else {
    regions_.upload(1, GL_R8UI, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_BYTE, &no_region);
  }
  colour_table_.upload(2, GL_RGBA8, Colormap::k_size, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                       in.colormap->table().data());
  const std::uint8_t no_particle[4] = {0, 0, 0, 0};
  if (in.particles) {
    particles_.upload(3, GL_RGBA8, in.plot.width, in.plot.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      in.particles);
  } else {
    particles_.upload(3, GL_RGBA8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, no_particle);
  }

  gl.Disable(GL_BLEND);
  gl.Disable(GL_DEPTH_TEST);
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(in.background.r / 255.0f, in.background.g / 255.0f, in.background.b / 255.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  // Upside down: the plot's framebuffer rows are its image rows; the shader counts y up from
  // the image's bottom.
  const int plot_bottom = height - in.plot.y - in.plot.height;
  gl.Viewport(in.plot.x, in.plot.y, in.plot.width, in.plot.height);

  const bool log = in.scale.scale == ColourScale::log;
  const bool show_regions = in.regions && with_cells;
  const unsigned variant =
      (log ? 1u : 0u) | (show_regions ? 2u : 0u) | (in.particles ? 4u : 0u);
  std::unique_ptr<GlProgram>& compiled = programs_[variant];
  if (!compiled) {
    compiled = std::make_unique<GlProgram>(gl, k_vertex_shader, fragment_shader(variant));
  }
  const GlProgram& program = *compiled;
  gl.UseProgram(program.id());
  gl.Uniform1i(program.uniform("field_cells"), 0);
  gl.Uniform1i(program.uniform("cell_regions"), 1);
  gl.Uniform1i(program.uniform("colour_table"), 2);
  gl.Uniform1i(program.uniform("particle_layer"), 3);
  gl.Uniform2f(program.uniform("plot_origin"), static_cast<float>(in.plot.x),
               static_cast<float>(plot_bottom));
  gl.Uniform1f(program.uniform("image_height"), static_cast<float>(height));
  gl.Uniform2f(program.uniform("cell_scale"), static_cast<float>(in.cell_scale_x),
               static_cast<float>(in.cell_scale_y));
  gl.Uniform2f(program.uniform("cell_offset"), static_cast<float>(in.cell_offset_x),
               static_cast<float>(in.cell_offset_y));
  gl.Uniform2i(program.uniform("cell_count"), with_cells ? in.nx : 0, with_cells ? in.ny : 0);
  gl.Uniform2f(program.uniform("value_range"),
               static_cast<float>(log ? std::log10(in.scale.low) : in.scale.low),
               static_cast<float>(log ? std::log10(in.scale.high) : in.scale.high));
  set_colour(gl, program.uniform("outside_colour"), in.outside);
  set_colour(gl, program.uniform("invalid_colour"), in.invalid);
  set_colour(gl, program.uniform("active_tint"), k_active_colour, k_active_cell_tint);
  set_colour(gl, program.uniform("boundary_tint"), k_boundary_colour, k_boundary_cell_tint);
  vertex_array_.bind();
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  check_gl(gl, "field pass draw");

  if (image.width() != width || image.height() != height) image = Image(width, height);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  check_gl(gl, "field pass read-back");
}

}  // namespace blast::render
