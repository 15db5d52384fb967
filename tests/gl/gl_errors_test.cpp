// SPDX-License-Identifier: MIT
// GL error semantics through the C API, table-driven. Each row: a setup of valid calls, one
// invalid call, the error GL 1.5 names for it (section in the row), and a full snapshot of
// the readable state (gl_test_util.h) that must be the same before and after: GL 1.5 §2.5,
// "the command generating the error is ignored; it has no effect on GL state or framebuffer
// contents" (OUT_OF_MEMORY aside). Then: every entry point GL forbids between glBegin and
// glEnd (§2.6.3), the ones it allows, and calls without a current context.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "gl_test_util.h"

namespace {

using sgl::gltest::errorName;
using sgl::gltest::GlTest;
using sgl::gltest::StateSnapshot;
using sgl::gltest::takeSnapshot;

struct ErrorCase {
    std::string name;
    const char* spec;             ///< the GL 1.5 section that names the error
    std::function<void()> setup;  ///< valid calls before the snapshot (may be empty)
    std::function<void()> call;   ///< the invalid call
    GLenum expected;
};

// Client data the array rows point at (a triangle over the whole 16x16 target).
const GLfloat kTriangle[] = {-1, -1, 3, -1, -1, 3};
const GLubyte kIndices[] = {0, 1, 2};
const GLfloat kV4[4] = {0.5f, 0.25f, 0.125f, 1.0f};

void vertexArraySetup() {
    glVertexPointer(2, GL_FLOAT, 0, kTriangle);
    glEnableClientState(GL_VERTEX_ARRAY);
}

/// A buffer object 1 bound to `target` with 64 bytes 0, 1, ..., 63.
void bufferSetup(GLenum target = GL_ARRAY_BUFFER) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(target, b);
    unsigned char bytes[64];
    for (int i = 0; i < 64; ++i) bytes[i] = static_cast<unsigned char>(i);
    glBufferData(target, 64, bytes, GL_STATIC_DRAW);
}

/// A list 1 that translates the modelview by (1, 2, 3), so executing it shows.
void listSetup() {
    glNewList(1, GL_COMPILE);
    glTranslatef(1, 2, 3);
    glEndList();
}

std::vector<ErrorCase> badInputCases() {
    const auto none = std::function<void()>();
    std::vector<ErrorCase> c = {
        // ---- Capabilities (§2.5: an out-of-range enum is INVALID_ENUM).
        {"EnableBadCap", "2.5", none, [] { glEnable(0x1234); }, GL_INVALID_ENUM},
        {"DisableBadCap", "2.5", none, [] { glDisable(GL_TRIANGLES); }, GL_INVALID_ENUM},
        {"EnableClientArrayCap", "2.8 (client state is EnableClientState's)", none,
         [] { glEnable(GL_VERTEX_ARRAY); }, GL_INVALID_ENUM},
        {"EnableLightPastMaxLights", "2.14.1", none, [] { glEnable(GL_LIGHT0 + 8); },
         GL_INVALID_ENUM},
        {"IsEnabledBadCap", "6.1.1", none, [] { EXPECT_FALSE(glIsEnabled(0x1234)); },
         GL_INVALID_ENUM},
        {"EnableClientStateBad", "2.8", none, [] { glEnableClientState(GL_DEPTH_TEST); },
         GL_INVALID_ENUM},
        {"DisableClientStateBad", "2.8", vertexArraySetup,
         [] { glDisableClientState(GL_LIGHTING); }, GL_INVALID_ENUM},
        // ---- Lighting (§2.14.2, §2.14.3).
        {"LightBadLight", "2.14.2", none, [] { glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1); },
         GL_INVALID_ENUM},
        {"LightBelowLight0", "2.14.2", none, [] { glLightf(GL_LIGHT0 - 1, GL_SPOT_EXPONENT, 1); },
         GL_INVALID_ENUM},
        {"LightfvBadLight", "2.14.2", none, [] { glLightfv(GL_LIGHT0 + 9, GL_AMBIENT, kV4); },
         GL_INVALID_ENUM},
        {"LightBadPname", "2.14.2", none, [] { glLightf(GL_LIGHT0, GL_SHININESS, 1); },
         GL_INVALID_ENUM},
        {"LightfvMaterialPname", "2.14.2", none, [] { glLightfv(GL_LIGHT1, GL_EMISSION, kV4); },
         GL_INVALID_ENUM},
        {"LightScalarAmbient", "2.14.2 (scalar form, vector parameter)", none,
         [] { glLightf(GL_LIGHT0, GL_AMBIENT, 1); }, GL_INVALID_ENUM},
        {"LightiScalarDiffuse", "2.14.2", none, [] { glLighti(GL_LIGHT0, GL_DIFFUSE, 1); },
         GL_INVALID_ENUM},
        {"LightScalarPosition", "2.14.2", none, [] { glLightf(GL_LIGHT2, GL_POSITION, 1); },
         GL_INVALID_ENUM},
        {"LightScalarSpotDirection", "2.14.2", none,
         [] { glLightf(GL_LIGHT0, GL_SPOT_DIRECTION, 1); }, GL_INVALID_ENUM},
        {"SpotExponentNegative", "2.14.2 (range [0, 128])", none,
         [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1); }, GL_INVALID_VALUE},
        {"SpotExponent129", "2.14.2", none, [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129); },
         GL_INVALID_VALUE},
        {"SpotExponentfv200", "2.14.2", none,
         [] {
             const GLfloat v[4] = {200, 0, 0, 0};
             glLightfv(GL_LIGHT3, GL_SPOT_EXPONENT, v);
         },
         GL_INVALID_VALUE},
        {"SpotExponentNaN", "2.14.2 (NaN is not in [0, 128])", none,
         [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, std::nanf("")); }, GL_INVALID_VALUE},
        {"SpotCutoff91", "2.14.2 (range [0, 90] or 180)", none,
         [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91); }, GL_INVALID_VALUE},
        {"SpotCutoff179", "2.14.2", none, [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 179); },
         GL_INVALID_VALUE},
        {"SpotCutoffNegative", "2.14.2", none, [] { glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, -1); },
         GL_INVALID_VALUE},
        {"SpotCutoffNaN", "2.14.2", none,
         [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, std::nanf("")); }, GL_INVALID_VALUE},
        {"ConstantAttenuationNegative", "2.14.2", none,
         [] { glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.5f); }, GL_INVALID_VALUE},
        {"LinearAttenuationNegative", "2.14.2", none,
         [] { glLightf(GL_LIGHT4, GL_LINEAR_ATTENUATION, -1); }, GL_INVALID_VALUE},
        {"QuadraticAttenuationNegative", "2.14.2", none,
         [] { glLighti(GL_LIGHT7, GL_QUADRATIC_ATTENUATION, -3); }, GL_INVALID_VALUE},
        {"MaterialBadFace", "2.14.2", none, [] { glMaterialf(GL_LEFT, GL_SHININESS, 1); },
         GL_INVALID_ENUM},
        {"MaterialfvBadFace", "2.14.2", none, [] { glMaterialfv(GL_FRONT_LEFT, GL_DIFFUSE, kV4); },
         GL_INVALID_ENUM},
        {"MaterialScalarDiffuse", "2.14.2", none, [] { glMaterialf(GL_FRONT, GL_DIFFUSE, 1); },
         GL_INVALID_ENUM},
        {"MaterialiScalarAmbientAndDiffuse", "2.14.2", none,
         [] { glMateriali(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 1); }, GL_INVALID_ENUM},
        {"MaterialLightPname", "2.14.2", none, [] { glMaterialfv(GL_FRONT, GL_POSITION, kV4); },
         GL_INVALID_ENUM},
        {"MaterialSpotExponent", "2.14.2", none, [] { glMaterialf(GL_FRONT, GL_SPOT_EXPONENT, 1); },
         GL_INVALID_ENUM},
        {"ShininessNegative", "2.14.2 (range [0, 128])", none,
         [] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, -1); }, GL_INVALID_VALUE},
        {"Shininess129", "2.14.2", none, [] { glMateriali(GL_FRONT, GL_SHININESS, 129); },
         GL_INVALID_VALUE},
        {"ShininessfvHuge", "2.14.2", none,
         [] {
             const GLfloat v[4] = {1e30f, 0, 0, 0};
             glMaterialfv(GL_BACK, GL_SHININESS, v);
         },
         GL_INVALID_VALUE},
        {"GetMaterialFrontAndBack", "6.1.3 (face is FRONT or BACK)", none,
         [] {
             GLfloat v[4] = {-7, -7, -7, -7};
             glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
             EXPECT_EQ(v[0], -7.0f);
         },
         GL_INVALID_ENUM},
        {"GetMaterialAmbientAndDiffuse", "6.1.3", none,
         [] {
             GLint v[4] = {-7, -7, -7, -7};
             glGetMaterialiv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, v);
             EXPECT_EQ(v[0], -7);
         },
         GL_INVALID_ENUM},
        {"GetMaterialBadPname", "6.1.3", none,
         [] {
             GLfloat v[4] = {-7, -7, -7, -7};
             glGetMaterialfv(GL_BACK, GL_SPOT_CUTOFF, v);
             EXPECT_EQ(v[0], -7.0f);
         },
         GL_INVALID_ENUM},
        {"GetLightBadLight", "6.1.3", none,
         [] {
             GLfloat v[4] = {-7, -7, -7, -7};
             glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v);
             EXPECT_EQ(v[0], -7.0f);
         },
         GL_INVALID_ENUM},
        {"GetLightBadPname", "6.1.3", none,
         [] {
             GLint v[4] = {-7, -7, -7, -7};
             glGetLightiv(GL_LIGHT0, GL_EMISSION, v);
             EXPECT_EQ(v[0], -7);
         },
         GL_INVALID_ENUM},
        {"LightModelBadPname", "2.14.2", none, [] { glLightModelf(0x1234, 1); }, GL_INVALID_ENUM},
        {"LightModelScalarAmbient", "2.14.2", none,
         [] { glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1); }, GL_INVALID_ENUM},
        {"LightModelColorControlBad", "2.14.2", none,
         [] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT); }, GL_INVALID_ENUM},
        {"LightModelColorControlNegative", "2.14.2", none,
         [] { glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, -1.0f); }, GL_INVALID_ENUM},
        {"LightModelColorControlHuge", "2.14.2", none,
         [] { glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 1e30f); }, GL_INVALID_ENUM},
        {"ColorMaterialBadFace", "2.14.3", none, [] { glColorMaterial(GL_LEFT, GL_DIFFUSE); },
         GL_INVALID_ENUM},
        {"ColorMaterialBadMode", "2.14.3", none, [] { glColorMaterial(GL_FRONT, GL_SHININESS); },
         GL_INVALID_ENUM},
        {"ColorMaterialPositionMode", "2.14.3", [] { glEnable(GL_COLOR_MATERIAL); },
         [] { glColorMaterial(GL_FRONT_AND_BACK, GL_POSITION); }, GL_INVALID_ENUM},
        // ---- Fog (§3.10).
        {"FogBadMode", "3.10", none, [] { glFogi(GL_FOG_MODE, GL_FRONT); }, GL_INVALID_ENUM},
        {"FogModeNegative", "3.10", none, [] { glFogf(GL_FOG_MODE, -1.0f); }, GL_INVALID_ENUM},
        {"FogModeHuge", "3.10", none, [] { glFogf(GL_FOG_MODE, 1e30f); }, GL_INVALID_ENUM},
        {"FogDensityNegative", "3.10", none, [] { glFogf(GL_FOG_DENSITY, -0.5f); },
         GL_INVALID_VALUE},
        {"FogivDensityNegative", "3.10", none,
         [] {
             const GLint v[4] = {-1, 0, 0, 0};
             glFogiv(GL_FOG_DENSITY, v);
         },
         GL_INVALID_VALUE},
        {"FogBadPname", "3.10", none, [] { glFogf(0x1234, 1); }, GL_INVALID_ENUM},
        {"FogScalarColor", "3.10", none, [] { glFogf(GL_FOG_COLOR, 1); }, GL_INVALID_ENUM},
        // ---- Display lists (§5.4).
        {"NewListZero", "5.4", none, [] { glNewList(0, GL_COMPILE); }, GL_INVALID_VALUE},
        {"NewListBadMode", "5.4", none, [] { glNewList(1, GL_TRIANGLES); }, GL_INVALID_ENUM},
        {"NewListNested", "5.4", [] { glNewList(1, GL_COMPILE); }, [] { glNewList(2, GL_COMPILE); },
         GL_INVALID_OPERATION},
        {"EndListWithoutNewList", "5.4", listSetup, [] { glEndList(); }, GL_INVALID_OPERATION},
        {"GenListsNegative", "5.4", none, [] { EXPECT_EQ(glGenLists(-1), 0u); }, GL_INVALID_VALUE},
        {"DeleteListsNegative", "5.4", listSetup, [] { glDeleteLists(1, -1); }, GL_INVALID_VALUE},
        {"CallListsBadType", "5.4", listSetup,
         [] {
             const GLdouble names[1] = {1};
             glCallLists(1, GL_DOUBLE, names);
         },
         GL_INVALID_ENUM},
        {"CallListsNegativeCount", "5.4", listSetup,
         [] {
             const GLubyte names[1] = {1};
             glCallLists(-1, GL_UNSIGNED_BYTE, names);
         },
         GL_INVALID_VALUE},
        // ---- Vertex arrays (§2.8, table 2.4 sizes and types).
        {"VertexPointerSize1", "2.8", none, [] { glVertexPointer(1, GL_FLOAT, 0, kTriangle); },
         GL_INVALID_VALUE},
        {"VertexPointerSize5", "2.8", none, [] { glVertexPointer(5, GL_FLOAT, 0, kTriangle); },
         GL_INVALID_VALUE},
        {"VertexPointerByte", "2.8", none, [] { glVertexPointer(2, GL_BYTE, 0, kTriangle); },
         GL_INVALID_ENUM},
        {"VertexPointerUnsignedInt", "2.8", none,
         [] { glVertexPointer(3, GL_UNSIGNED_INT, 0, kTriangle); }, GL_INVALID_ENUM},
        {"VertexPointerNegativeStride", "2.8", none,
         [] { glVertexPointer(2, GL_FLOAT, -8, kTriangle); }, GL_INVALID_VALUE},
        {"NormalPointerUnsignedByte", "2.8", none,
         [] { glNormalPointer(GL_UNSIGNED_BYTE, 0, kTriangle); }, GL_INVALID_ENUM},
        {"NormalPointerNegativeStride", "2.8", none,
         [] { glNormalPointer(GL_FLOAT, -1, kTriangle); }, GL_INVALID_VALUE},
        {"ColorPointerSize2", "2.8", none, [] { glColorPointer(2, GL_FLOAT, 0, kTriangle); },
         GL_INVALID_VALUE},
        {"ColorPointerSize5", "2.8", none,
         [] { glColorPointer(5, GL_UNSIGNED_BYTE, 0, kTriangle); }, GL_INVALID_VALUE},
        {"ColorPointerBadType", "2.8", none, [] { glColorPointer(4, GL_2_BYTES, 0, kTriangle); },
         GL_INVALID_ENUM},
        {"ColorPointerNegativeStride", "2.8", none,
         [] { glColorPointer(4, GL_FLOAT, -4, kTriangle); }, GL_INVALID_VALUE},
        {"TexCoordPointerSize0", "2.8", none, [] { glTexCoordPointer(0, GL_FLOAT, 0, kTriangle); },
         GL_INVALID_VALUE},
        {"TexCoordPointerSize5", "2.8", none, [] { glTexCoordPointer(5, GL_FLOAT, 0, kTriangle); },
         GL_INVALID_VALUE},
        {"TexCoordPointerByte", "2.8", none, [] { glTexCoordPointer(2, GL_BYTE, 0, kTriangle); },
         GL_INVALID_ENUM},
        {"TexCoordPointerNegativeStride", "2.8", none,
         [] { glTexCoordPointer(2, GL_FLOAT, -2, kTriangle); }, GL_INVALID_VALUE},
        {"EdgeFlagPointerNegativeStride", "2.8", none, [] { glEdgeFlagPointer(-1, kIndices); },
         GL_INVALID_VALUE},
        {"InterleavedArraysBadFormat", "2.8", vertexArraySetup,
         [] { glInterleavedArrays(GL_RGBA, 0, kTriangle); }, GL_INVALID_ENUM},
        {"InterleavedArraysNegativeStride", "2.8", vertexArraySetup,
         [] { glInterleavedArrays(GL_C3F_V3F, -4, kTriangle); }, GL_INVALID_VALUE},
        {"DrawArraysBadMode", "2.8", vertexArraySetup, [] { glDrawArrays(GL_POLYGON + 1, 0, 3); },
         GL_INVALID_ENUM},
        {"DrawArraysNegativeCount", "2.8", vertexArraySetup,
         [] { glDrawArrays(GL_TRIANGLES, 0, -1); }, GL_INVALID_VALUE},
        {"DrawElementsBadMode", "2.8", vertexArraySetup,
         [] { glDrawElements(0x1234, 3, GL_UNSIGNED_BYTE, kIndices); }, GL_INVALID_ENUM},
        {"DrawElementsNegativeCount", "2.8", vertexArraySetup,
         [] { glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_BYTE, kIndices); }, GL_INVALID_VALUE},
        {"DrawElementsTypeInt", "2.8 (UNSIGNED_BYTE/SHORT/INT only)", vertexArraySetup,
         [] { glDrawElements(GL_TRIANGLES, 3, GL_INT, kIndices); }, GL_INVALID_ENUM},
        {"DrawElementsTypeFloat", "2.8", vertexArraySetup,
         [] { glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, kIndices); }, GL_INVALID_ENUM},
        {"DrawRangeElementsEndBeforeStart", "2.8", vertexArraySetup,
         [] { glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_BYTE, kIndices); },
         GL_INVALID_VALUE},
        {"DrawRangeElementsBadMode", "2.8", vertexArraySetup,
         [] { glDrawRangeElements(GL_POLYGON + 1, 0, 2, 3, GL_UNSIGNED_BYTE, kIndices); },
         GL_INVALID_ENUM},
        {"DrawRangeElementsNegativeCount", "2.8", vertexArraySetup,
         [] { glDrawRangeElements(GL_TRIANGLES, 0, 2, -1, GL_UNSIGNED_BYTE, kIndices); },
         GL_INVALID_VALUE},
        {"DrawRangeElementsBadType", "2.8", vertexArraySetup,
         [] { glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_SHORT, kIndices); }, GL_INVALID_ENUM},
        // ---- Buffer objects (§2.9).
        {"BindBufferBadTarget", "2.9", none, [] { glBindBuffer(GL_TEXTURE_2D, 1); },
         GL_INVALID_ENUM},
        {"GenBuffersNegative", "2.9", none,
         [] {
             GLuint b = 77;
             glGenBuffers(-1, &b);
             EXPECT_EQ(b, 77u);
         },
         GL_INVALID_VALUE},
        {"DeleteBuffersNegative", "2.9", [] { bufferSetup(); },
         [] {
             const GLuint b = 1;
             glDeleteBuffers(-1, &b);
         },
         GL_INVALID_VALUE},
        {"BufferDataBadTarget", "2.9", [] { bufferSetup(); },
         [] { glBufferData(GL_TEXTURE_2D, 4, kIndices, GL_STATIC_DRAW); }, GL_INVALID_ENUM},
        {"BufferDataBadUsage", "2.9", [] { bufferSetup(); },
         [] { glBufferData(GL_ARRAY_BUFFER, 3, kIndices, GL_FLOAT); }, GL_INVALID_ENUM},
        {"BufferDataNegativeSize", "2.9", [] { bufferSetup(); },
         [] { glBufferData(GL_ARRAY_BUFFER, -1, kIndices, GL_STATIC_DRAW); }, GL_INVALID_VALUE},
        {"BufferDataNoBuffer", "2.9 (buffer 0 bound)", none,
         [] { glBufferData(GL_ARRAY_BUFFER, 3, kIndices, GL_STATIC_DRAW); }, GL_INVALID_OPERATION},
        {"BufferSubDataNoBuffer", "2.9", [] { bufferSetup(); },
         [] { glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 3, kIndices); }, GL_INVALID_OPERATION},
        {"BufferSubDataBadTarget", "2.9", [] { bufferSetup(); },
         [] { glBufferSubData(GL_TEXTURE_2D, 0, 3, kIndices); }, GL_INVALID_ENUM},
        {"BufferSubDataPastEnd", "2.9 (offset + size > BUFFER_SIZE)", [] { bufferSetup(); },
         [] { glBufferSubData(GL_ARRAY_BUFFER, 62, 3, kIndices); }, GL_INVALID_VALUE},
        {"BufferSubDataNegativeOffset", "2.9", [] { bufferSetup(); },
         [] { glBufferSubData(GL_ARRAY_BUFFER, -1, 3, kIndices); }, GL_INVALID_VALUE},
        {"BufferSubDataNegativeSize", "2.9", [] { bufferSetup(); },
         [] { glBufferSubData(GL_ARRAY_BUFFER, 0, -3, kIndices); }, GL_INVALID_VALUE},
        {"BufferSubDataHugeOffset", "2.9", [] { bufferSetup(); },
         [] { glBufferSubData(GL_ARRAY_BUFFER, GLintptr(1) << 62, 3, kIndices); },
         GL_INVALID_VALUE},
        {"GetBufferSubDataPastEnd", "2.9", [] { bufferSetup(); },
         [] {
             unsigned char out[8] = {9, 9, 9, 9, 9, 9, 9, 9};
             glGetBufferSubData(GL_ARRAY_BUFFER, 60, 8, out);
             EXPECT_EQ(out[0], 9);
         },
         GL_INVALID_VALUE},
        {"MapBufferTwice", "2.9 (already mapped)",
         [] {
             bufferSetup();
             (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
         },
         [] { EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr); },
         GL_INVALID_OPERATION},
        {"MapBufferBadAccess", "2.9", [] { bufferSetup(); },
         [] { EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_STATIC_DRAW), nullptr); }, GL_INVALID_ENUM},
        {"MapBufferBadTarget", "2.9", [] { bufferSetup(); },
         [] { EXPECT_EQ(glMapBuffer(GL_TEXTURE_2D, GL_READ_ONLY), nullptr); }, GL_INVALID_ENUM},
        {"MapBufferNoBuffer", "2.9", none,
         [] { EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr); },
         GL_INVALID_OPERATION},
        {"UnmapUnmappedBuffer", "2.9", [] { bufferSetup(); },
         [] { EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE); }, GL_INVALID_OPERATION},
        {"UnmapNoBuffer", "2.9", none,
         [] { EXPECT_EQ(glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER), GL_FALSE); }, GL_INVALID_OPERATION},
        {"BufferSubDataOnMappedBuffer", "2.9",
         [] {
             bufferSetup();
             (void)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
         },
         [] { glBufferSubData(GL_ARRAY_BUFFER, 0, 3, kIndices); }, GL_INVALID_OPERATION},
        {"GetBufferSubDataOnMappedBuffer", "2.9",
         [] {
             bufferSetup();
             (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
         },
         [] {
             unsigned char out[4] = {9, 9, 9, 9};
             glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, out);
             EXPECT_EQ(out[0], 9);
         },
         GL_INVALID_OPERATION},
        {"DrawArraysFromMappedBuffer", "2.9 (sourcing a mapped buffer)",
         [] {
             GLuint b = 0;
             glGenBuffers(1, &b);
             glBindBuffer(GL_ARRAY_BUFFER, b);
             glBufferData(GL_ARRAY_BUFFER, sizeof kTriangle, kTriangle, GL_STATIC_DRAW);
             glVertexPointer(2, GL_FLOAT, 0, nullptr);
             glEnableClientState(GL_VERTEX_ARRAY);
             (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
         },
         [] { glDrawArrays(GL_TRIANGLES, 0, 3); }, GL_INVALID_OPERATION},
        {"DrawElementsFromMappedElementBuffer", "2.9",
         [] {
             vertexArraySetup();
             bufferSetup(GL_ELEMENT_ARRAY_BUFFER);
             (void)glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY);
         },
         [] { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, nullptr); }, GL_INVALID_OPERATION},
        {"GetBufferParameterBadPname", "6.1.13", [] { bufferSetup(); },
         [] {
             GLint v = -7;
             glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &v);
             EXPECT_EQ(v, -7);
         },
         GL_INVALID_ENUM},
        {"GetBufferParameterNoBuffer", "6.1.13", none,
         [] {
             GLint v = -7;
             glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
             EXPECT_EQ(v, -7);
         },
         GL_INVALID_OPERATION},
        // ---- Queries (§6.1).
        {"GetBooleanvBadPname", "6.1.1", none,
         [] {
             GLboolean v[16] = {7};
             glGetBooleanv(0x7777, v);
             EXPECT_EQ(v[0], 7);
         },
         GL_INVALID_ENUM},
        {"GetIntegervBadPname", "6.1.1", none,
         [] {
             GLint v[16] = {-7};
             glGetIntegerv(GL_TRIANGLES, v);
             EXPECT_EQ(v[0], -7);
         },
         GL_INVALID_ENUM},
        {"GetFloatvBadPname", "6.1.1", none,
         [] {
             GLfloat v[16] = {-7};
             glGetFloatv(GL_SPOT_EXPONENT, v);
             EXPECT_EQ(v[0], -7.0f);
         },
         GL_INVALID_ENUM},
        {"GetDoublevBadPname", "6.1.1", none,
         [] {
             GLdouble v[16] = {-7};
             glGetDoublev(0xffffffffu, v);
             EXPECT_EQ(v[0], -7.0);
         },
         GL_INVALID_ENUM},
        {"GetStringBadName", "6.1.11", none, [] { EXPECT_EQ(glGetString(GL_FLOAT), nullptr); },
         GL_INVALID_ENUM},
        {"GetPointervBadPname", "6.1.11", vertexArraySetup,
         [] {
             void* p = &p;
             glGetPointerv(GL_VERTEX_ARRAY_SIZE, &p);
             EXPECT_EQ(p, static_cast<void*>(&p));
         },
         GL_INVALID_ENUM},
    };
    return c;
}

// ---- Every entry point GL forbids between glBegin and glEnd (§2.6.3) ----------------------

/// The state the forbidden calls would change: a bound buffer with data, a texture, a list,
/// a vertex array, a pushed matrix, a light.
void richSetup() {
    bufferSetup();
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    const GLubyte texel[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 9};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    listSetup();
    glVertexPointer(2, GL_FLOAT, 0, kTriangle);
    glPushMatrix();
}

struct NamedCall {
    const char* name;
    std::function<void()> call;
};

std::vector<NamedCall> forbiddenInsideBeginEnd() {
    static const GLfloat m16[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
    static const GLdouble d16[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
    static const GLint i4[4] = {1, 2, 3, 4};
    static const GLubyte img[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    return {
        {"Enable", [] { glEnable(GL_BLEND); }},
        {"Disable", [] { glDisable(GL_DITHER); }},
        {"IsEnabled", [] { EXPECT_FALSE(glIsEnabled(GL_DITHER)); }},
        {"Clear", [] { glClear(GL_COLOR_BUFFER_BIT); }},
        {"ClearColor", [] { glClearColor(1, 1, 1, 1); }},
        {"ClearDepth", [] { glClearDepth(0.5); }},
        {"Viewport", [] { glViewport(1, 1, 2, 2); }},
        {"DepthRange", [] { glDepthRange(0.2, 0.3); }},
        {"Scissor", [] { glScissor(1, 1, 2, 2); }},
        {"DepthFunc", [] { glDepthFunc(GL_ALWAYS); }},
        {"DepthMask", [] { glDepthMask(GL_FALSE); }},
        {"ColorMask", [] { glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE); }},
        {"BlendFunc", [] { glBlendFunc(GL_ONE, GL_ONE); }},
        {"BlendFuncSeparate", [] { glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE); }},
        {"BlendEquation", [] { glBlendEquation(GL_MAX); }},
        {"BlendColor", [] { glBlendColor(1, 0, 1, 0); }},
        {"AlphaFunc", [] { glAlphaFunc(GL_LESS, 0.5f); }},
        {"CullFace", [] { glCullFace(GL_FRONT); }},
        {"FrontFace", [] { glFrontFace(GL_CW); }},
        {"ShadeModel", [] { glShadeModel(GL_FLAT); }},
        {"LineWidth", [] { glLineWidth(2); }},
        {"PointSize", [] { glPointSize(2); }},
        {"PolygonMode", [] { glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); }},
        {"PolygonOffset", [] { glPolygonOffset(1, 1); }},
        {"Hint", [] { glHint(GL_FOG_HINT, GL_NICEST); }},
        {"MatrixMode", [] { glMatrixMode(GL_TEXTURE); }},
        {"LoadIdentity", [] { glLoadIdentity(); }},
        {"LoadMatrixf", [] { glLoadMatrixf(m16); }},
        {"LoadMatrixd", [] { glLoadMatrixd(d16); }},
        {"MultMatrixf", [] { glMultMatrixf(m16); }},
        {"MultMatrixd", [] { glMultMatrixd(d16); }},
        {"LoadTransposeMatrixf", [] { glLoadTransposeMatrixf(m16); }},
        {"LoadTransposeMatrixd", [] { glLoadTransposeMatrixd(d16); }},
        {"MultTransposeMatrixf", [] { glMultTransposeMatrixf(m16); }},
        {"MultTransposeMatrixd", [] { glMultTransposeMatrixd(d16); }},
        {"PushMatrix", [] { glPushMatrix(); }},
        {"PopMatrix", [] { glPopMatrix(); }},
        {"Translatef", [] { glTranslatef(1, 2, 3); }},
        {"Translated", [] { glTranslated(1, 2, 3); }},
        {"Rotatef", [] { glRotatef(30, 0, 0, 1); }},
        {"Rotated", [] { glRotated(30, 0, 0, 1); }},
        {"Scalef", [] { glScalef(2, 2, 2); }},
        {"Scaled", [] { glScaled(2, 2, 2); }},
        {"Frustum", [] { glFrustum(-1, 1, -1, 1, 1, 10); }},
        {"Ortho", [] { glOrtho(-1, 1, -1, 1, -1, 1); }},
        {"Begin", [] { glBegin(GL_POINTS); }},
        {"Rectf", [] { glRectf(-1, -1, 1, 1); }},
        {"Recti", [] { glRecti(-1, -1, 1, 1); }},
        {"GenLists", [] { EXPECT_EQ(glGenLists(1), 0u); }},
        {"NewList", [] { glNewList(5, GL_COMPILE); }},
        {"EndList", [] { glEndList(); }},
        {"DeleteLists", [] { glDeleteLists(1, 1); }},
        {"IsList", [] { EXPECT_FALSE(glIsList(1)); }},
        {"ListBase", [] { glListBase(3); }},
        {"Lightf", [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3); }},
        {"Lightfv", [] { glLightfv(GL_LIGHT1, GL_DIFFUSE, kV4); }},
        {"Lightiv", [] { glLightiv(GL_LIGHT1, GL_POSITION, i4); }},
        {"LightModelf", [] { glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1); }},
        {"LightModelfv", [] { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, kV4); }},
        {"ColorMaterial", [] { glColorMaterial(GL_FRONT, GL_EMISSION); }},
        {"GetLightfv",
         [] {
             GLfloat v[4] = {-7, -7, -7, -7};
             glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
             EXPECT_EQ(v[0], -7.0f);
         }},
        {"GetLightiv",
         [] {
             GLint v[4] = {-7, -7, -7, -7};
             glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
             EXPECT_EQ(v[0], -7);
         }},
        {"GetMaterialfv",
         [] {
             GLfloat v[4] = {-7, -7, -7, -7};
             glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
             EXPECT_EQ(v[0], -7.0f);
         }},
        {"GetMaterialiv",
         [] {
             GLint v[4] = {-7, -7, -7, -7};
             glGetMaterialiv(GL_BACK, GL_SHININESS, v);
             EXPECT_EQ(v[0], -7);
         }},
        {"Fogf", [] { glFogf(GL_FOG_DENSITY, 0.25f); }},
        {"Fogi", [] { glFogi(GL_FOG_MODE, GL_LINEAR); }},
        {"Fogfv", [] { glFogfv(GL_FOG_COLOR, kV4); }},
        {"VertexPointer", [] { glVertexPointer(3, GL_FLOAT, 12, kTriangle); }},
        {"NormalPointer", [] { glNormalPointer(GL_FLOAT, 0, kTriangle); }},
        {"ColorPointer", [] { glColorPointer(3, GL_FLOAT, 0, kTriangle); }},
        {"TexCoordPointer", [] { glTexCoordPointer(2, GL_FLOAT, 0, kTriangle); }},
        {"EdgeFlagPointer", [] { glEdgeFlagPointer(0, kIndices); }},
        {"EnableClientState", [] { glEnableClientState(GL_VERTEX_ARRAY); }},
        {"DisableClientState", [] { glDisableClientState(GL_COLOR_ARRAY); }},
        {"InterleavedArrays", [] { glInterleavedArrays(GL_C3F_V3F, 0, kTriangle); }},
        {"GetPointerv",
         [] {
             void* p = &p;
             glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
             EXPECT_EQ(p, static_cast<void*>(&p));
         }},
        {"DrawArrays", [] { glDrawArrays(GL_TRIANGLES, 0, 3); }},
        {"DrawElements", [] { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, kIndices); }},
        {"DrawRangeElements",
         [] { glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_BYTE, kIndices); }},
        {"GenBuffers",
         [] {
             GLuint b = 77;
             glGenBuffers(1, &b);
             EXPECT_EQ(b, 77u);
         }},
        {"DeleteBuffers",
         [] {
             const GLuint b = 1;
             glDeleteBuffers(1, &b);
         }},
        {"IsBuffer", [] { EXPECT_FALSE(glIsBuffer(1)); }},
        {"BindBuffer", [] { glBindBuffer(GL_ARRAY_BUFFER, 0); }},
        {"BufferData", [] { glBufferData(GL_ARRAY_BUFFER, 3, kIndices, GL_DYNAMIC_DRAW); }},
        {"BufferSubData", [] { glBufferSubData(GL_ARRAY_BUFFER, 0, 3, kIndices); }},
        {"GetBufferSubData",
         [] {
             unsigned char out[4] = {99, 99, 99, 99};
             glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, out);
             EXPECT_EQ(out[1], 99);
         }},
        {"MapBuffer", [] { EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr); }},
        {"UnmapBuffer", [] { EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE); }},
        {"GetBufferParameteriv",
         [] {
             GLint v = -7;
             glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
             EXPECT_EQ(v, -7);
         }},
        {"GetBufferPointerv",
         [] {
             void* p = &p;
             glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
             EXPECT_EQ(p, static_cast<void*>(&p));
         }},
        {"GetBooleanv",
         [] {
             GLboolean v[4] = {7, 7, 7, 7};
             glGetBooleanv(GL_DITHER, v);
             EXPECT_EQ(v[0], 7);
         }},
        {"GetIntegerv",
         [] {
             GLint v[4] = {-7, -7, -7, -7};
             glGetIntegerv(GL_VIEWPORT, v);
             EXPECT_EQ(v[0], -7);
         }},
        {"GetFloatv",
         [] {
             GLfloat v[4] = {-7, -7, -7, -7};
             glGetFloatv(GL_LINE_WIDTH, v);
             EXPECT_EQ(v[0], -7.0f);
         }},
        {"GetDoublev",
         [] {
             GLdouble v[16] = {-7};
             glGetDoublev(GL_MODELVIEW_MATRIX, v);
             EXPECT_EQ(v[0], -7.0);
         }},
        {"GetString", [] { EXPECT_EQ(glGetString(GL_VENDOR), nullptr); }},
        {"GetError", [] { EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)); }},
        {"Flush", [] { glFlush(); }},
        {"Finish", [] { glFinish(); }},
        {"GenTextures",
         [] {
             GLuint t = 77;
             glGenTextures(1, &t);
             EXPECT_EQ(t, 77u);
         }},
        {"DeleteTextures",
         [] {
             const GLuint t = 1;
             glDeleteTextures(1, &t);
         }},
        {"IsTexture", [] { EXPECT_FALSE(glIsTexture(1)); }},
        {"BindTexture", [] { glBindTexture(GL_TEXTURE_2D, 0); }},
        {"TexImage2D",
         [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); }},
        {"TexSubImage2D",
         [] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); }},
        {"CopyTexImage2D", [] { glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 2, 0); }},
        {"CopyTexSubImage2D", [] { glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1); }},
        {"TexParameteri",
         [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); }},
        {"TexEnvi", [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL); }},
        {"GetTexParameteriv",
         [] {
             GLint v = -7;
             glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
             EXPECT_EQ(v, -7);
         }},
        {"GetTexLevelParameteriv",
         [] {
             GLint v = -7;
             glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
             EXPECT_EQ(v, -7);
         }},
        {"GetTexEnviv",
         [] {
             GLint v = -7;
             glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
             EXPECT_EQ(v, -7);
         }},
        {"GetTexImage",
         [] {
             GLubyte out[16] = {77};
             glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
             EXPECT_EQ(out[0], 77);
         }},
        {"PixelStorei", [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 1); }},
        {"ReadPixels",
         [] {
             GLubyte out[4] = {77, 77, 77, 77};
             glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
             EXPECT_EQ(out[0], 77);
         }},
        {"PrioritizeTextures",
         [] {
             const GLuint t = 1;
             const GLclampf p = 0.5f;
             glPrioritizeTextures(1, &t, &p);
         }},
    };
}

std::vector<ErrorCase> allCases() {
    std::vector<ErrorCase> cases = badInputCases();
    for (NamedCall& f : forbiddenInsideBeginEnd()) {
        auto call = f.call;
        cases.push_back({std::string("InsideBeginEnd_") + f.name, "2.6.3", richSetup,
                         [call] {
                             glBegin(GL_TRIANGLES);
                             call();
                             glEnd();
                         },
                         GL_INVALID_OPERATION});
    }
    // glUnmapBuffer of a mapped buffer and glEndList of a list being compiled: calls that
    // are valid outside but not inside.
    cases.push_back({"InsideBeginEnd_UnmapMappedBuffer", "2.6.3",
                     [] {
                         richSetup();
                         (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
                     },
                     [] {
                         glBegin(GL_TRIANGLES);
                         EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE);
                         glEnd();
                     },
                     GL_INVALID_OPERATION});
    cases.push_back({"InsideBeginEnd_EndListWhileCompiling", "2.6.3",
                     [] {
                         richSetup();
                         glNewList(2, GL_COMPILE_AND_EXECUTE);
                     },
                     [] {
                         glBegin(GL_TRIANGLES);
                         glEndList();
                         glEnd();
                     },
                     GL_INVALID_OPERATION});
    return cases;
}

const std::vector<ErrorCase>& cases() {
    static const std::vector<ErrorCase> c = allCases();
    return c;
}

class GlErrors : public GlTest, public ::testing::WithParamInterface<size_t> {};

TEST_P(GlErrors, RightErrorAndNoStateChange) {
    const ErrorCase& c = cases()[GetParam()];
    SCOPED_TRACE(c.name + " (GL 1.5 §" + c.spec + ")");
    if (c.setup) c.setup();
    ASSERT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "setup";
    const StateSnapshot before = takeSnapshot(&ctx().pixels());
    ASSERT_EQ(errorName(before.error), errorName(GL_NO_ERROR)) << "snapshot";
    c.call();
    EXPECT_EQ(errorName(glGetError()), errorName(c.expected));
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR)) << "glGetError clears the flag";
    const StateSnapshot after = takeSnapshot(&ctx().pixels());
    EXPECT_EQ(errorName(after.error), errorName(GL_NO_ERROR)) << "snapshot";
    EXPECT_EQ(before.diff(after), "") << "state changed";
}

INSTANTIATE_TEST_SUITE_P(Table, GlErrors, ::testing::Range(size_t(0), cases().size()),
                         [](const auto& p) { return cases()[p.param].name; });

// ---- What GL allows between glBegin and glEnd (§2.6.3) -----------------------------------

TEST_F(GlTest, AllowedInsideBeginEndRaiseNoError) {
    richSetup();
    glEnableClientState(GL_VERTEX_ARRAY);
    glNewList(2, GL_COMPILE);
    glVertex2f(0, 0);
    glEndList();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glColor4ub(1, 2, 3, 4);
    glNormal3f(0, 0, 1);
    glNormal3b(1, 2, 3);
    glTexCoord2f(0, 1);
    glTexCoord4i(1, 2, 3, 4);
    glEdgeFlag(GL_FALSE);
    glEdgeFlag(GL_TRUE);
    glMaterialf(GL_FRONT, GL_SHININESS, 3);
    glMaterialfv(GL_BACK, GL_DIFFUSE, kV4);
    glArrayElement(1);
    glCallList(2);
    const GLubyte names[1] = {2};
    glCallLists(1, GL_UNSIGNED_BYTE, names);
    glVertex3f(0, 0, 0);
    glVertex4d(0, 0, 0, 1);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_NO_ERROR));
    GLfloat shininess = 0;
    glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
    EXPECT_EQ(shininess, 3.0f);  // glMaterial took effect inside glBegin/glEnd
}

TEST_F(GlTest, ErrorsOfAllowedCommandsInsideBeginEnd) {
    // An allowed command keeps its own errors there (§2.6.3 restricts which, not how).
    glBegin(GL_POINTS);
    glMaterialf(GL_FRONT, GL_SHININESS, 200);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_VALUE));
    glBegin(GL_POINTS);
    glCallLists(1, GL_DOUBLE, kV4);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_ENUM));
}

TEST_F(GlTest, ListExecutedInsideBeginEndRejectsForbiddenCommands) {
    // A list called between glBegin and glEnd runs its commands there: glTranslate is
    // INVALID_OPERATION and ignored, the vertices are specified (§2.6.3, §5.4).
    glNewList(1, GL_COMPILE);
    glTranslatef(5, 0, 0);
    glVertex2f(-1, -1);
    glVertex2f(3, -1);
    glVertex2f(-1, 3);
    glEndList();
    glBegin(GL_TRIANGLES);
    glCallList(1);
    glEnd();
    EXPECT_EQ(errorName(glGetError()), errorName(GL_INVALID_OPERATION));
    const auto mv = sgl::gltest::getMatrix(GL_MODELVIEW_MATRIX);
    EXPECT_EQ(mv[12], 0.0);
    EXPECT_EQ(ctx().px(8, 8)[0], 255);  // the triangle covers the target, white
}

// ---- No current context: every kind of call is a no-op, queries return 0 / NULL ----------

TEST_F(GlTest, NoCurrentContextEveryKindOfCallIsANoOp) {
    glEnable(GL_DEPTH_TEST);
    glTranslatef(1, 2, 3);
    bufferSetup();
    listSetup();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const StateSnapshot before = takeSnapshot(&ctx().pixels());

    ASSERT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0));
    ASSERT_EQ(OSMesaGetCurrentContext(), nullptr);
    // Commands of every area, valid and invalid.
    glEnable(0x1234);
    glDisable(GL_DEPTH_TEST);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, -1, -1);
    glLoadIdentity();
    glPushMatrix();
    glPopMatrix();
    glPopMatrix();
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(3, -1);
    glVertex2f(-1, 3);
    glEnd();
    glRectf(-1, -1, 1, 1);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 5);
    glMaterialf(GL_FRONT, GL_SHININESS, 5);
    glFogf(GL_FOG_DENSITY, -1);
    glNewList(1, GL_COMPILE);
    glEndList();
    glCallList(1);
    glDeleteLists(1, 1);
    glVertexPointer(2, GL_FLOAT, 0, kTriangle);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, kIndices);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBufferData(GL_ARRAY_BUFFER, 4, kIndices, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, kIndices);
    const GLuint one = 1;
    glDeleteBuffers(1, &one);
    glDeleteTextures(1, &one);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glFlush();
    glFinish();
    // Queries: nothing written, 0 / NULL / FALSE returned.
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
    EXPECT_EQ(glIsEnabled(GL_DITHER), GL_FALSE);
    EXPECT_EQ(glIsList(1), GL_FALSE);
    EXPECT_EQ(glIsBuffer(1), GL_FALSE);
    EXPECT_EQ(glIsTexture(1), GL_FALSE);
    EXPECT_EQ(glGenLists(3), 0u);
    EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE);
    GLuint names[2] = {77, 77};
    glGenBuffers(2, names);
    glGenTextures(2, names);
    EXPECT_EQ(names[0], 77u);
    GLint iv[16] = {-7};
    glGetIntegerv(GL_VIEWPORT, iv);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, iv);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
    glGetMaterialiv(GL_FRONT, GL_DIFFUSE, iv);
    EXPECT_EQ(iv[0], -7);
    GLfloat fv[16] = {-7};
    glGetFloatv(GL_MODELVIEW_MATRIX, fv);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fv);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, fv);
    EXPECT_EQ(fv[0], -7.0f);
    GLdouble dv[16] = {-7};
    glGetDoublev(GL_MODELVIEW_MATRIX, dv);
    EXPECT_EQ(dv[0], -7.0);
    GLboolean bv[16] = {7};
    glGetBooleanv(GL_DEPTH_TEST, bv);
    EXPECT_EQ(bv[0], 7);
    void* p = &p;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    EXPECT_EQ(p, static_cast<void*>(&p));
    unsigned char bytes[4] = {9, 9, 9, 9};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
    EXPECT_EQ(bytes[0], 9);

    // The context that was current saw none of it.
    ASSERT_TRUE(ctx().makeCurrent());
    const StateSnapshot after = takeSnapshot(&ctx().pixels());
    EXPECT_EQ(errorName(after.error), errorName(GL_NO_ERROR));
    EXPECT_EQ(before.diff(after), "");
}

TEST_F(GlTest, DestroyedCurrentContextLeavesNoCurrentContext) {
    OSMesaDestroyContext(ctx().release());
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    glClear(GL_COLOR_BUFFER_BIT);  // must not touch the freed context
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(glGetString(GL_RENDERER), nullptr);
}

}  // namespace
