// SPDX-License-Identifier: MIT
// The lighting equation and the Context methods of glLight, glMaterial, glLightModel,
// glColorMaterial and glFog (GL 1.5 §2.14, §3.10), with the errors §2.14.2 and §3.10 name.
#include "gl/lighting.h"

#include <algorithm>
#include <cmath>

#include "gl/context.h"
#include "gl/enums.h"
#include "math/mat.h"

namespace sgl::gl {

LightingState::LightingState() {
    // GL 1.5 table 6.11: light 0 is white, the others black.
    lights[0].diffuse = vec4(1, 1, 1, 1);
    lights[0].specular = vec4(1, 1, 1, 1);
}

namespace {

/// n ⊙ v of §2.14.1: max(dot, 0).
float dotClamped(const vec3& a, const vec3& b) { return std::max(dot(a, b), 0.0f); }

}  // namespace

PreparedLights prepareLights(const LightingState& s) {
    PreparedLights p;
    for (size_t i = 0; i < p.size(); ++i) {
        p[i].spotDirection = normalize(s.lights[i].spotDirection);
        p[i].spotCosCutoff = std::cos(radians(s.lights[i].spotCutoff));
    }
    return p;
}

LitColor evaluateLighting(const LightingState& s, const PreparedLights& prepared, const Material& m,
                          const vec3& eye, const vec3& n) {
    // c = e_cm + a_cm * a_cs + sum over lights of
    //     att_i spot_i [a_cm a_cli + (n ⊙ VP_pli) d_cm d_cli + f_i (n ⊙ h_i)^s_rm s_cm s_cli]
    vec3 color = m.emission.xyz() + m.ambient.xyz() * s.modelAmbient.xyz();
    vec3 specularSum(0.0f);
    const vec3 toEye = s.localViewer ? normalize(-eye) : vec3(0, 0, 1);
    for (size_t li = 0; li < s.lights.size(); ++li) {
        const LightSource& l = s.lights[li];
        if (!l.enabled) continue;
        vec3 vp;  // unit vector from the vertex to the light
        float attenuation = 1.0f;
        if (l.position.w != 0.0f) {
            const vec3 d = l.position.xyz() / l.position.w - eye;
            const float dist = length(d);
            vp = dist > 0.0f ? d / dist : vec3(0.0f);
            attenuation = 1.0f / (l.attenuation[0] + l.attenuation[1] * dist +
                                  l.attenuation[2] * dist * dist);
        } else {
            vp = normalize(l.position.xyz());
        }
        float spot = 1.0f;
        if (l.spotCutoff != 180.0f) {
            const float c = dotClamped(-vp, prepared[li].spotDirection);
            spot = c >= prepared[li].spotCosCutoff ? std::pow(c, l.spotExponent) : 0.0f;
        }
        const float k = attenuation * spot;
        if (k == 0.0f) continue;
        const float diffuse = dotClamped(n, vp);
        vec3 term =
            m.ambient.xyz() * l.ambient.xyz() + diffuse * (m.diffuse.xyz() * l.diffuse.xyz());
        // f_i; the specular term is skipped when it is zero (a black specular material or
        // light, the default): pow is the costliest call here, and adding zero changes nothing
        // that survives the clamp.
        const vec3 specularColor = m.specular.xyz() * l.specular.xyz();
        if (diffuse != 0.0f && !(specularColor == vec3(0.0f))) {
            const vec3 h = normalize(vp + toEye);
            const float spec = std::pow(dotClamped(n, h), m.shininess);
            const vec3 st = spec * specularColor;
            if (s.separateSpecular)
                specularSum += k * st;
            else
                term += st;
        }
        color += k * term;
    }
    LitColor out;
    out.primary = vec4(clamp(color, 0.0f, 1.0f), std::clamp(m.diffuse.w, 0.0f, 1.0f));
    out.secondary = clamp(specularSum, 0.0f, 1.0f);
    return out;
}

void applyColorMaterial(GLenum mode, const vec4& color, Material& m) {
    switch (mode) {
        case GL_AMBIENT:
            m.ambient = color;
            break;
        case GL_DIFFUSE:
            m.diffuse = color;
            break;
        case GL_SPECULAR:
            m.specular = color;
            break;
        case GL_EMISSION:
            m.emission = color;
            break;
        case GL_AMBIENT_AND_DIFFUSE:
            m.ambient = m.diffuse = color;
            break;
        default:
            break;
    }
}

// ---- Context methods ---------------------------------------------------------------------

namespace {

bool isColorMaterialMode(GLenum m) {
    return m == GL_EMISSION || m == GL_AMBIENT || m == GL_DIFFUSE || m == GL_SPECULAR ||
           m == GL_AMBIENT_AND_DIFFUSE;
}

vec4 vec4Of(const float* p) { return {p[0], p[1], p[2], p[3]}; }

/// An enum passed as a float parameter (glLightModelf / glFogf), truncated as an integer
/// conversion would be; a value no GLenum has (negative, huge, NaN) is 0, which no enum
/// parameter accepts, so the caller reports INVALID_ENUM (casting it would be undefined).
GLenum enumParam(float v) { return v >= 0.0f && v < 4294967296.0f ? GLenum(v) : GLenum(0); }

}  // namespace

void Context::light(GLenum lightName, GLenum pname, const float* p, int count) {
    if (!outside()) return;
    if (lightName < GL_LIGHT0 || lightName >= GL_LIGHT0 + MaxLights)
        return setError(GL_INVALID_ENUM);
    LightSource& l = lighting_.lights[lightName - GL_LIGHT0];
    const bool vector = count > 1;
    const mat4& mv = modelview_.top();
    switch (pname) {
        case GL_AMBIENT:
        case GL_DIFFUSE:
        case GL_SPECULAR:
        case GL_POSITION:
        case GL_SPOT_DIRECTION:
            if (!vector) return setError(GL_INVALID_ENUM);
            break;
        // §2.14.2 ranges, written so that NaN (in no range) is INVALID_VALUE too.
        case GL_SPOT_EXPONENT:
            if (!(p[0] >= 0.0f && p[0] <= 128.0f)) return setError(GL_INVALID_VALUE);
            break;
        case GL_SPOT_CUTOFF:
            if (!(p[0] >= 0.0f && p[0] <= 90.0f) && p[0] != 180.0f)
                return setError(GL_INVALID_VALUE);
            break;
        case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION:
        case GL_QUADRATIC_ATTENUATION:
            if (!(p[0] >= 0.0f)) return setError(GL_INVALID_VALUE);
            break;
        default:
            return setError(GL_INVALID_ENUM);
    }
    switch (pname) {
        case GL_AMBIENT:
            l.ambient = vec4Of(p);
            break;
        case GL_DIFFUSE:
            l.diffuse = vec4Of(p);
            break;
        case GL_SPECULAR:
            l.specular = vec4Of(p);
            break;
        // §2.14.2: position and spot direction are transformed by the modelview matrix (its
        // upper 3x3 for the direction) when they are specified.
        case GL_POSITION:
            l.position = mv * vec4Of(p);
            break;
        case GL_SPOT_DIRECTION:
            l.spotDirection = toMat3(mv) * vec3(p[0], p[1], p[2]);
            break;
        case GL_SPOT_EXPONENT:
            l.spotExponent = p[0];
            break;
        case GL_SPOT_CUTOFF:
            l.spotCutoff = p[0];
            break;
        case GL_CONSTANT_ATTENUATION:
            l.attenuation[0] = p[0];
            break;
        case GL_LINEAR_ATTENUATION:
            l.attenuation[1] = p[0];
            break;
        case GL_QUADRATIC_ATTENUATION:
            l.attenuation[2] = p[0];
            break;
        default:
            break;
    }
}

void Context::material(GLenum face, GLenum pname, const float* p, int count) {
    // glMaterial is one of the few commands allowed between glBegin and glEnd (§2.6.3); the
    // vertices of the primitive being specified all use the material current at glEnd.
    if (!isFaceEnum(face)) return setError(GL_INVALID_ENUM);
    const bool vector = count > 1;
    switch (pname) {
        case GL_AMBIENT:
        case GL_DIFFUSE:
        case GL_SPECULAR:
        case GL_EMISSION:
        case GL_AMBIENT_AND_DIFFUSE:
        case GL_COLOR_INDEXES:
            if (!vector) return setError(GL_INVALID_ENUM);
            break;
        case GL_SHININESS:
            if (!(p[0] >= 0.0f && p[0] <= 128.0f)) return setError(GL_INVALID_VALUE);  // NaN too
            break;
        default:
            return setError(GL_INVALID_ENUM);
    }
    for (Material* m : {&lighting_.front, &lighting_.back}) {
        if ((m == &lighting_.front && face == GL_BACK) ||
            (m == &lighting_.back && face == GL_FRONT))
            continue;
        if (pname == GL_SHININESS)
            m->shininess = p[0];
        else if (pname != GL_COLOR_INDEXES)  // colour-index mode only
            applyColorMaterial(pname, vec4Of(p), *m);
    }
}

void Context::lightModel(GLenum pname, const float* p, int count) {
    if (!outside()) return;
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT:
            if (count < 4) return setError(GL_INVALID_ENUM);
            lighting_.modelAmbient = vec4Of(p);
            return;
        case GL_LIGHT_MODEL_LOCAL_VIEWER:
            lighting_.localViewer = p[0] != 0.0f;
            return;
        case GL_LIGHT_MODEL_TWO_SIDE:
            lighting_.twoSide = p[0] != 0.0f;
            return;
        case GL_LIGHT_MODEL_COLOR_CONTROL: {
            const GLenum v = enumParam(p[0]);
            if (v != GL_SINGLE_COLOR && v != GL_SEPARATE_SPECULAR_COLOR)
                return setError(GL_INVALID_ENUM);
            lighting_.separateSpecular = v == GL_SEPARATE_SPECULAR_COLOR;
            return;
        }
        default:
            return setError(GL_INVALID_ENUM);
    }
}

void Context::colorMaterial(GLenum face, GLenum mode) {
    if (!outside()) return;
    if (!isFaceEnum(face) || !isColorMaterialMode(mode)) return setError(GL_INVALID_ENUM);
    lighting_.colorMaterialFace = face;
    lighting_.colorMaterialMode = mode;
    trackColorMaterial();
}

void Context::trackColorMaterial() {
    // §2.14.3: while COLOR_MATERIAL is enabled the selected material parameters track the
    // current colour (the draw applies per-vertex colours; this keeps the stored state true).
    if (!lighting_.colorMaterial) return;
    const GLenum face = lighting_.colorMaterialFace;
    if (face != GL_BACK)
        applyColorMaterial(lighting_.colorMaterialMode, current_.color, lighting_.front);
    if (face != GL_FRONT)
        applyColorMaterial(lighting_.colorMaterialMode, current_.color, lighting_.back);
}

void Context::fog(GLenum pname, const float* p, int count) {
    if (!outside()) return;
    switch (pname) {
        case GL_FOG_MODE: {
            const GLenum m = enumParam(p[0]);
            if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) return setError(GL_INVALID_ENUM);
            fog_.mode = m;
            return;
        }
        case GL_FOG_DENSITY:
            if (!(p[0] >= 0.0f)) return setError(GL_INVALID_VALUE);  // §3.10, NaN too
            fog_.density = p[0];
            return;
        case GL_FOG_START:
            fog_.start = p[0];
            return;
        case GL_FOG_END:
            fog_.end = p[0];
            return;
        case GL_FOG_INDEX:
            return;  // colour-index mode only
        case GL_FOG_COLOR:
            if (count < 4) return setError(GL_INVALID_ENUM);
            fog_.color = clamp(vec4Of(p), 0.0f, 1.0f);
            return;
        default:
            return setError(GL_INVALID_ENUM);
    }
}

bool Context::getLight(GLenum lightName, GLenum pname, float* out) {
    if (!outside()) return false;
    if (lightName < GL_LIGHT0 || lightName >= GL_LIGHT0 + MaxLights) {
        setError(GL_INVALID_ENUM);
        return false;
    }
    const LightSource& l = lighting_.lights[lightName - GL_LIGHT0];
    auto put = [&](const vec4& v) { std::copy(&v.x, &v.x + 4, out); };
    switch (pname) {
        case GL_AMBIENT:
            put(l.ambient);
            return true;
        case GL_DIFFUSE:
            put(l.diffuse);
            return true;
        case GL_SPECULAR:
            put(l.specular);
            return true;
        case GL_POSITION:
            put(l.position);
            return true;
        case GL_SPOT_DIRECTION:
            out[0] = l.spotDirection.x, out[1] = l.spotDirection.y, out[2] = l.spotDirection.z;
            return true;
        case GL_SPOT_EXPONENT:
            out[0] = l.spotExponent;
            return true;
        case GL_SPOT_CUTOFF:
            out[0] = l.spotCutoff;
            return true;
        case GL_CONSTANT_ATTENUATION:
            out[0] = l.attenuation[0];
            return true;
        case GL_LINEAR_ATTENUATION:
            out[0] = l.attenuation[1];
            return true;
        case GL_QUADRATIC_ATTENUATION:
            out[0] = l.attenuation[2];
            return true;
        default:
            setError(GL_INVALID_ENUM);
            return false;
    }
}

bool Context::getMaterial(GLenum face, GLenum pname, float* out) {
    if (!outside()) return false;
    if (face != GL_FRONT && face != GL_BACK) {
        setError(GL_INVALID_ENUM);
        return false;
    }
    const Material& m = face == GL_FRONT ? lighting_.front : lighting_.back;
    auto put = [&](const vec4& v) { std::copy(&v.x, &v.x + 4, out); };
    switch (pname) {
        case GL_AMBIENT:
            put(m.ambient);
            return true;
        case GL_DIFFUSE:
            put(m.diffuse);
            return true;
        case GL_SPECULAR:
            put(m.specular);
            return true;
        case GL_EMISSION:
            put(m.emission);
            return true;
        case GL_SHININESS:
            out[0] = m.shininess;
            return true;
        case GL_COLOR_INDEXES:
            out[0] = 0, out[1] = 1, out[2] = 1;
            return true;
        default:
            setError(GL_INVALID_ENUM);
            return false;
    }
}

}  // namespace sgl::gl
