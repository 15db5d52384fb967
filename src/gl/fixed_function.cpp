// SPDX-License-Identifier: MIT
#include "gl/fixed_function.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "shader/builtin_programs.h"

namespace sgl::gl {

namespace {

/// GL 1.5 §3.10 equations (3.24)-(3.26): the fog factor for eye distance c, clamped.
float fogFactor(const FogState& f, float c) {
    float v = 1.0f;
    switch (f.mode) {
        case GL_LINEAR:
            v = f.end != f.start ? (f.end - c) / (f.end - f.start) : 1.0f;
            break;
        case GL_EXP:
            v = std::exp(-f.density * c);
            break;
        case GL_EXP2:
            v = std::exp(-(f.density * c) * (f.density * c));
            break;
        default:
            break;
    }
    return std::clamp(v, 0.0f, 1.0f);
}

void store(VertexOut& out, int slot, const float* v, int n) {
    for (int k = 0; k < n; ++k) out.varyings[slot + k] = v[k];
}

}  // namespace

FixedFunctionProgram::FixedFunctionProgram(const FixedFunctionState& s) : s_(s) {
    const mat3 mv3 = toMat3(s_.eyeFromObject);
    normalFromObject_ = normalMatrix(s_.eyeFromObject).value_or(mv3);
    // GL 1.5 §2.11.3: RESCALE_NORMAL multiplies by f = 1 / |(m31, m32, m33)|, the third row
    // of inverse(mat3(modelview)), which is the third column of the normal matrix (its
    // transpose). NORMALIZE, when also enabled, makes the scale moot.
    if (s_.lighting.enabled && s_.lighting.rescaleNormal && !s_.lighting.normalize) {
        const float len = length(normalFromObject_[2]);
        rescale_ = len > 0.0f ? 1.0f / len : 1.0f;
    }
    const bool lit = s_.lighting.enabled;
    if (lit) lights_ = prepareLights(s_.lighting);
    twoSided_ = lit && s_.lighting.twoSide;
    secondary_ = lit && s_.lighting.separateSpecular;
    int n = 4;  // front (or only) primary colour in slots 0..3
    auto take = [&](int count) {
        const int slot = n;
        n += count;
        return slot;
    };
    if (secondary_) frontSecondary_ = take(3);
    if (twoSided_) back_ = take(4);
    if (twoSided_ && secondary_) backSecondary_ = take(3);
    if (s_.texturing) texCoord_ = take(4);
    if (s_.fog.enabled) fogCoord_ = take(1);
    layout_.count = n;
    // Colours follow glShadeModel; texture coordinates and fog are always smooth.
    const Interpolation colors = s_.flat ? Interpolation::Flat : Interpolation::Smooth;
    layout_.set(0, 4, colors);
    if (frontSecondary_ >= 0) layout_.set(frontSecondary_, 3, colors);
    if (back_ >= 0) layout_.set(back_, 4, colors);
    if (backSecondary_ >= 0) layout_.set(backSecondary_, 3, colors);

    // The configurations the vertex lanes cover: unlit, or lit with the front primary colour
    // only, no colour material, no spot light and no specular term (their product is zero for
    // every light, so evaluateLighting skips it); no texture coordinates or fog. The per-light
    // constants are computed here as evaluateLighting computes them per vertex, so the lanes see
    // the same floats.
    const LightingState& l = s_.lighting;
    bool lanes =
        !twoSided_ && !secondary_ && texCoord_ < 0 && fogCoord_ < 0 && !(lit && l.colorMaterial);
    LitVertexInput u{};
    u.lighting = lit;
    for (size_t li = 0; lanes && lit && li < l.lights.size(); ++li) {
        const LightSource& ls = l.lights[li];
        if (!ls.enabled) continue;
        if (ls.spotCutoff != 180.0f ||
            !(l.front.specular.xyz() * ls.specular.xyz() == vec3(0.0f))) {
            lanes = false;
            break;
        }
        LitVertexInput::Light& o = u.light[u.lights++];
        o.positional = ls.position.w != 0.0f;
        const vec3 p = o.positional ? ls.position.xyz() / ls.position.w : vec3(0.0f);
        const vec3 d = o.positional ? vec3(0.0f) : normalize(ls.position.xyz());
        const vec3 ambient = l.front.ambient.xyz() * ls.ambient.xyz();
        const vec3 diffuse = l.front.diffuse.xyz() * ls.diffuse.xyz();
        for (int c = 0; c < 3; ++c) {
            o.position[c] = p[c];
            o.direction[c] = d[c];
            o.attenuation[c] = ls.attenuation[c];
            o.ambient[c] = ambient[c];
            o.diffuse[c] = diffuse[c];
        }
    }
    if (lanes) {
        static_assert(sizeof(mat4) == sizeof u.clipFromObject &&
                      sizeof(mat3) == sizeof u.normalFromObject);
        std::memcpy(u.clipFromObject, &s_.clipFromObject, sizeof u.clipFromObject);
        std::memcpy(u.eyeFromObject, &s_.eyeFromObject, sizeof u.eyeFromObject);
        std::memcpy(u.normalFromObject, &normalFromObject_, sizeof u.normalFromObject);
        u.normalize = l.normalize;
        u.rescale = rescale_;
        const vec3 base = l.front.emission.xyz() + l.front.ambient.xyz() * l.modelAmbient.xyz();
        for (int c = 0; c < 3; ++c) u.base[c] = base[c];
        u.alpha = std::clamp(l.front.diffuse.w, 0.0f, 1.0f);
        litLanes_ = u;
    }
}

void FixedFunctionProgram::vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                                    VertexOut* out) const {
    if (!litLanes_) return Program::vertices(in, indices, count, out);
    VertexLaneBatch batch;
    fetchLanes<4>(in.attrib[attrib::Position], indices, count, batch.position);
    if (litLanes_->lighting)
        fetchLanes<3>(in.attrib[attrib::Normal], indices, count, batch.normal);
    else
        fetchLanes<4>(in.attrib[attrib::Color], indices, count, batch.color);
    litVertices(*litLanes_, batch, count, out);
}

bool FixedFunctionProgram::directColor(DirectColor& out) const {
    if (texCoord_ >= 0 || secondary_ || fogCoord_ >= 0 || s_.alphaTest || twoSided_) return false;
    // A component equal at every vertex interpolates to itself exactly (v0 + w1 (v1 - v0) +
    // w2 (v2 - v0) with zero differences, the kernel's form, for the finite weights of covered
    // fragments), so reporting it as a constant gives fragment()'s pixels and saves the
    // perspective weights where nothing else varies (a glColor draw without lighting, as
    // ConstantColorProgram). vertex() clamps colours to [0, 1] (§2.14.6).
    const std::optional<vec4> c =
        s_.constantColor ? std::optional(clamp(*s_.constantColor, 0.0f, 1.0f)) : std::nullopt;
    if (!s_.lighting.enabled) {
        if (c) {
            out = {0, 0, *c};
            return true;
        }
        out = {0, 4, vec4(0, 0, 0, 1)};
        return true;
    }
    // Lit: the alpha is the front material's diffuse alpha (lighting.cpp), which colour
    // material replaces by the vertex colour's when it tracks the diffuse colour.
    const LightingState& l = s_.lighting;
    const bool tracksDiffuse =
        l.colorMaterial && l.colorMaterialFace != GL_BACK &&
        (l.colorMaterialMode == GL_DIFFUSE || l.colorMaterialMode == GL_AMBIENT_AND_DIFFUSE);
    if (!tracksDiffuse || c) {
        const float a = tracksDiffuse ? c->w : l.front.diffuse.w;
        out = {0, 3, vec4(0, 0, 0, std::clamp(a, 0.0f, 1.0f))};
        return true;
    }
    out = {0, 4, vec4(0, 0, 0, 1)};
    return true;
}

void FixedFunctionProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    const vec4 p = in.attrib[attrib::Position].fetch(index);
    out.gl_Position = s_.clipFromObject * p;
    // §2.14.6: colours are clamped to [0, 1] whether or not lighting computed them.
    const vec4 color = clamp(in.attrib[attrib::Color].fetch(index), 0.0f, 1.0f);
    const bool needEye = s_.lighting.enabled || fogCoord_ >= 0;
    const vec4 eye = needEye ? s_.eyeFromObject * p : vec4();
    if (!s_.lighting.enabled) {
        store(out, 0, &color.x, 4);
    } else {
        const LightingState& l = s_.lighting;
        vec3 n = normalFromObject_ * vec3(in.attrib[attrib::Normal].fetch(index));
        if (l.normalize) {
            const float len = length(n);
            if (len > 0.0f) n = n / len;
        } else {
            n = n * rescale_;
        }
        const vec3 e = eye.w != 0.0f ? eye.xyz() / eye.w : eye.xyz();
        // The material, with glColorMaterial's components replaced by this vertex's colour
        // (a copy only when colour material is on).
        const GLenum cmFace = l.colorMaterialFace;
        auto materialOf = [&](const Material& m, bool tracked,
                              Material& scratch) -> const Material& {
            if (!tracked) return m;
            scratch = m;
            applyColorMaterial(l.colorMaterialMode, color, scratch);
            return scratch;
        };
        Material scratch;
        const LitColor f = evaluateLighting(
            l, lights_, materialOf(l.front, l.colorMaterial && cmFace != GL_BACK, scratch), e, n);
        store(out, 0, &f.primary.x, 4);
        if (frontSecondary_ >= 0) store(out, frontSecondary_, &f.secondary.x, 3);
        if (twoSided_) {
            const LitColor b = evaluateLighting(
                l, lights_, materialOf(l.back, l.colorMaterial && cmFace != GL_FRONT, scratch), e,
                -n);
            store(out, back_, &b.primary.x, 4);
            if (backSecondary_ >= 0) store(out, backSecondary_, &b.secondary.x, 3);
        }
    }
    if (texCoord_ >= 0) {
        const vec4 t = s_.texFromObject * in.attrib[attrib::TexCoord].fetch(index);
        store(out, texCoord_, &t.x, 4);
    }
    // The fog coordinate is the eye-plane distance |z_e| (GL 1.5 §3.10 allows it in place of
    // the Euclidean distance, and it is what Mesa uses by default).
    if (fogCoord_ >= 0) out.varyings[fogCoord_] = std::abs(eye.z);
}

void FixedFunctionProgram::fragment(FragmentQuad& quad) const {
    vec4 c[4];
    for (int i = 0; i < 4; ++i) {
        const bool back = twoSided_ && !quad.gl_FrontFacing;
        c[i] = quad.varying4(back ? back_ : 0, i);
    }
    if (texCoord_ >= 0) {
        // Projective texture coordinates: (s/q, t/q), per lane (helper lanes included, so the
        // level of detail sees the quad's derivatives).
        float s[4], t[4];
        for (int i = 0; i < 4; ++i) {
            const float q = quad.varying(texCoord_ + 3, i);
            const float inv = q != 0.0f ? 1.0f / q : 0.0f;
            s[i] = quad.varying(texCoord_, i) * inv;
            t[i] = quad.varying(texCoord_ + 1, i) * inv;
        }
        vec4 texel[4];
        s_.texture.image->sampleQuad(s_.texture.sampler, s, t, texel);
        for (int i = 0; i < 4; ++i)
            c[i] = applyTexEnv(s_.texEnv, s_.texture.baseFormat, c[i], texel[i]);
    }
    if (secondary_) {  // §3.9: the colour sum after texturing
        for (int i = 0; i < 4; ++i) {
            const int slot = twoSided_ && !quad.gl_FrontFacing ? backSecondary_ : frontSecondary_;
            const vec3 sum = min(c[i].xyz() + quad.varying3(slot, i), vec3(1.0f));
            c[i] = vec4(sum, c[i].w);
        }
    }
    if (fogCoord_ >= 0) {
        for (int i = 0; i < 4; ++i) {
            const float f = fogFactor(s_.fog, quad.varying(fogCoord_, i));
            c[i] = vec4(mix(s_.fog.color.xyz(), c[i].xyz(), f), c[i].w);
        }
    }
    for (int i = 0; i < 4; ++i) {
        quad.gl_FragColor[i] = c[i];
        // §4.1.4: the alpha test compares the final alpha, clamped, with the clamped reference.
        if (s_.alphaTest && !compare(s_.alphaFunc, std::clamp(c[i].w, 0.0f, 1.0f), s_.alphaRef))
            quad.discard(i);
    }
}

}  // namespace sgl::gl
