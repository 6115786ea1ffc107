#pragma once
// The OpenGL backend's programs: the glyph program (slice stacks and volume draws) and the impostor
// program in variants compiled on first use (shaders.h), and the line program.
#include <epoxy/gl.h>

#include <map>
#include <string>

#include "vol/render_gl/detail/shaders.h"

namespace vol::gl::detail {

/// Compiles and links a program. @throws std::runtime_error with the info log.
GLuint linkProgram(const std::string& vertex, const std::string& fragment, const char* name);

struct GlyphProgram {
    GLuint id = 0;
    GLint viewProj = -1, textureSize = -1, ambient = -1, specular = -1, texturedMask = -1, texturePattern = -1, slabSamples = -1;
    GLint clip = -1;
};

struct ImpostorProgram {
    GLuint id = 0;
    GLint viewport = -1, ambient = -1, specular = -1, texturedMask = -1, texturePattern = -1, topRight = -1;
};

struct LineProgram {
    GLuint id = 0;
    GLint viewProj = -1;
};

class Programs {
public:
    Programs();  // compiles the line program and the plain glyph variant: a shader error shows at once
    ~Programs();
    Programs(const Programs&) = delete;
    Programs& operator=(const Programs&) = delete;

    const GlyphProgram& glyph(const GlyphVariant& v);
    const ImpostorProgram& impostor(const ImpostorVariant& v);
    const LineProgram& line() const { return line_; }

private:
    std::map<int, GlyphProgram> glyph_;
    std::map<int, ImpostorProgram> impostor_;
    LineProgram line_;
};

}  // namespace vol::gl::detail
