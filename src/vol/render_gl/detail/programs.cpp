#include "vol/render_gl/detail/programs.h"

#include <fmt/format.h>

#include <stdexcept>

#include "vol/slicing/shading_volume.h"

namespace vol::gl::detail {

namespace {

// Throws with the info log when a shader or program object failed (status false), deleting it first.
void throwUnless(GLint status, GLuint object, void (*getLog)(GLuint, GLsizei, GLsizei*, GLchar*), void (*destroy)(GLuint),
                 const std::string& what) {
    if (status) return;
    char log[4096] = {};
    getLog(object, sizeof log, nullptr, log);
    destroy(object);
    throw std::runtime_error(fmt::format("gl::Renderer: {}: {}", what, log));
}

GLuint compile(GLenum kind, const std::string& source, const char* name) {
    GLuint s = glCreateShader(kind);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    throwUnless(ok, s, glGetShaderInfoLog, glDeleteShader, fmt::format("shader {} failed to compile", name));
    return s;
}

}  // namespace

GLuint linkProgram(const std::string& vertex, const std::string& fragment, const char* name) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment, name);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    throwUnless(ok, p, glGetProgramInfoLog, glDeleteProgram, fmt::format("program {} failed to link", name));
    return p;
}

Programs::Programs() {
    line_.id = linkProgram(kLineVertex, kLineFragment, "line");
    line_.viewProj = glGetUniformLocation(line_.id, "uViewProj");
    glyph({});
    impostor({});
}

Programs::~Programs() {
    for (auto& [k, p] : glyph_) glDeleteProgram(p.id);
    for (auto& [k, p] : impostor_) glDeleteProgram(p.id);
    glDeleteProgram(line_.id);
}

const GlyphProgram& Programs::glyph(const GlyphVariant& v) {
    if (auto it = glyph_.find(v.key()); it != glyph_.end()) return it->second;
    const std::string defines = glyphDefines(v);
    GlyphProgram p;
    p.id = linkProgram("#version 430 core\n" + defines + kGlyphVertex, fragmentHeader(defines) + glyphFragment(v), "glyph");
    p.viewProj = glGetUniformLocation(p.id, "uViewProj");
    p.textureSize = glGetUniformLocation(p.id, "uTextureSize");
    p.ambient = glGetUniformLocation(p.id, "uAmbient");
    p.specular = glGetUniformLocation(p.id, "uSpecular");
    p.texturedMask = glGetUniformLocation(p.id, "uTexturedMask");
    p.texturePattern = glGetUniformLocation(p.id, "uTexturePattern");
    p.slabSamples = glGetUniformLocation(p.id, "uSlabSamples");
    p.clip = glGetUniformLocation(p.id, "uClip");
    glUseProgram(p.id);
    glUniform1i(glGetUniformLocation(p.id, "uSlices"), 0);
    glUniform1i(glGetUniformLocation(p.id, "uPalettes"), 1);
    if (const GLint normals = glGetUniformLocation(p.id, "uNormals"); normals >= 0) glUniform3fv(normals, 256, &normalTable()[0].x);
    glUseProgram(0);
    return glyph_.emplace(v.key(), p).first->second;
}

const ImpostorProgram& Programs::impostor(const ImpostorVariant& v) {
    if (auto it = impostor_.find(v.key()); it != impostor_.end()) return it->second;
    const std::string defines = impostorDefines(v);
    ImpostorProgram p;
    p.id = linkProgram("#version 430 core\n" + std::string(kImpostorVertex), fragmentHeader(defines) + kImpostorFragment, "impostor");
    p.viewport = glGetUniformLocation(p.id, "uViewport");
    p.ambient = glGetUniformLocation(p.id, "uAmbient");
    p.specular = glGetUniformLocation(p.id, "uSpecular");
    p.texturedMask = glGetUniformLocation(p.id, "uTexturedMask");
    p.texturePattern = glGetUniformLocation(p.id, "uTexturePattern");
    p.topRight = glGetUniformLocation(p.id, "uTopRight");
    glUseProgram(p.id);
    glUniform1i(glGetUniformLocation(p.id, "uImpostors"), 2);
    glUniform1i(glGetUniformLocation(p.id, "uPalettes"), 1);
    glUseProgram(0);
    return impostor_.emplace(v.key(), p).first->second;
}

}  // namespace vol::gl::detail
