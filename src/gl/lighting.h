// SPDX-License-Identifier: MIT
// Fixed-function lighting and fog state (GL 1.5 §2.14, §3.10) and the lighting equation
// itself. Positions and directions are stored in eye coordinates, as glLight transforms them
// by the modelview matrix current at the call. The Context methods that set this state
// (glLight, glMaterial, glLightModel, glColorMaterial, glFog) are in lighting.cpp.
#pragma once

#include <GL/gl.h>

#include <array>

#include "math/vec.h"

namespace sgl::gl {

constexpr int MaxLights = 8;  ///< GL_MAX_LIGHTS (GL 1.5 minimum)

/// One light source, GL 1.5 table 6.11 defaults (light 0 differs: diffuse and specular white).
struct LightSource {
    vec4 ambient{0, 0, 0, 1};
    vec4 diffuse{0, 0, 0, 1};
    vec4 specular{0, 0, 0, 1};
    vec4 position{0, 0, 1, 0};         ///< eye coordinates; w = 0 is a directional light
    vec3 spotDirection{0, 0, -1};      ///< eye coordinates
    float spotExponent = 0.0f;         ///< [0, 128]
    float spotCutoff = 180.0f;         ///< degrees, [0, 90] or 180 (no spot)
    float attenuation[3] = {1, 0, 0};  ///< constant, linear, quadratic
    bool enabled = false;
};

/// One face's material, GL 1.5 table 6.10 defaults.
struct Material {
    vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
    vec4 specular{0, 0, 0, 1};
    vec4 emission{0, 0, 0, 1};
    float shininess = 0.0f;  ///< [0, 128]
};

struct LightingState {
    bool enabled = false;  ///< GL_LIGHTING
    std::array<LightSource, MaxLights> lights;
    Material front, back;
    vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1};  ///< GL_LIGHT_MODEL_AMBIENT
    bool localViewer = false;                ///< GL_LIGHT_MODEL_LOCAL_VIEWER
    bool twoSide = false;                    ///< GL_LIGHT_MODEL_TWO_SIDE
    bool separateSpecular = false;           ///< GL_LIGHT_MODEL_COLOR_CONTROL
    bool colorMaterial = false;              ///< GL_COLOR_MATERIAL
    GLenum colorMaterialFace = GL_FRONT_AND_BACK;
    GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
    bool normalize = false;      ///< GL_NORMALIZE
    bool rescaleNormal = false;  ///< GL_RESCALE_NORMAL

    LightingState();
};

/// glFog state, GL 1.5 table 6.14 defaults.
struct FogState {
    bool enabled = false;
    GLenum mode = GL_EXP;
    float density = 1.0f, start = 0.0f, end = 1.0f;
    vec4 color{0, 0, 0, 0};
};

/// What the lighting equation needs of each light that does not depend on the vertex,
/// computed once per draw (prepareLights) rather than per vertex.
struct PreparedLight {
    vec3 spotDirection;   ///< unit length
    float spotCosCutoff;  ///< cos(spotCutoff); unused when spotCutoff is 180
};
using PreparedLights = std::array<PreparedLight, MaxLights>;
PreparedLights prepareLights(const LightingState& s);

/// The colours the lighting equation gives one vertex for one face.
struct LitColor {
    vec4 primary;    ///< clamped to [0, 1]
    vec3 secondary;  ///< the specular sum with GL_SEPARATE_SPECULAR_COLOR, else 0
};

/// GL 1.5 §2.14.1 equation (2.5) for a vertex at eye position `eye` (w divided out) with the
/// unit eye-space normal `n` (already flipped for back faces) and material `m`.
LitColor evaluateLighting(const LightingState& s, const PreparedLights& prepared, const Material& m,
                          const vec3& eye, const vec3& n);

/// Applies glColorMaterial: the components `mode` selects take `color`.
void applyColorMaterial(GLenum mode, const vec4& color, Material& m);

}  // namespace sgl::gl
