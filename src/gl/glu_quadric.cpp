// SPDX-License-Identifier: MIT
// GLU quadrics (GLU 1.3 §6): gluNewQuadric and its state, gluSphere, gluCylinder, gluDisk and
// gluPartialDisk as streams of public GL calls (glBegin/glNormal3f/glTexCoord2f/glVertex3f).
//
// The streams reproduce those of Mesa's libGLU (SGI's reference implementation) call for call
// and bit for bit, so that a program renders the same image with either library; the
// differential test tests/glu/glu_trace_test.cpp checks it. That fixes details the spec
// leaves open: which primitives (fans at the sphere's poles unless texturing, quad strips,
// line strips), the walk order, where normals are given, and the float arithmetic: angles
// are computed in double and rounded to float, sin/cos are taken in double of that float and
// rounded to float, radii per ring are `double - float * (float(j) / n)`, and so on. The
// exact operand types below are what make the bits agree; do not "simplify" them.
//
// Object space: x = r sin(theta), y = r cos(theta), theta measured from +y towards +x; the
// sphere's and cylinder's axis is z, the sphere's stacks run from +z (j = 0) to -z.
#include <GL/gl.h>
#include <GL/glu.h>

#include <array>
#include <cmath>
#include <new>

/// The opaque GLUquadric of <GL/glu.h>: the settings of GLU 1.3 §6.2 with their defaults.
struct GLUquadric {
    GLenum drawStyle = GLU_FILL;
    GLenum normals = GLU_SMOOTH;
    GLenum orientation = GLU_OUTSIDE;
    bool texture = false;
    void(GLAPIENTRY* errorCallback)(GLenum) = nullptr;
};

namespace {

constexpr double Pi = 3.14159265358979323846;

/// Mesa's libGLU keeps per-slice tables of 240 entries and clamps slices (and the sphere's
/// stacks) to 239; clamping the same way keeps the streams equal for large counts.
constexpr int MaxDivisions = 239;
using Table = std::array<float, MaxDivisions + 1>;

void report(GLUquadric* q, GLenum error) {
    if (q->errorCallback) q->errorCallback(error);
}

/// sin and cos of a float angle, evaluated in double and rounded to float.
float sinOf(float angle) { return float(std::sin(double(angle))); }
float cosOf(float angle) { return float(std::cos(double(angle))); }

/// Texture coordinate along `count` divisions: float(i) / float(count).
float fraction(int i, int count) { return float(i) / float(count); }

/// sin/cos of the slice angles 2 pi (i + offset) / slices for i < slices, scaled by `scale`
/// in double; entry `slices` repeats entry 0 so the ring closes exactly.
void sliceTables(int slices, double offset, double scale, Table& s, Table& c) {
    for (int i = 0; i < slices; ++i) {
        // offset 0: the vertex angles; -0.5: the face-centre angles (flat normals). i + 0.0
        // is exact, so offset 0 gives libGLU's 2 pi i / slices bit for bit.
        const float angle = float(2 * Pi * (i + offset) / slices);
        s[i] = float(scale * std::sin(double(angle)));
        c[i] = float(scale * std::cos(double(angle)));
    }
    s[slices] = s[0];
    c[slices] = c[0];
}

// ---- Sphere --------------------------------------------------------------------------------

void sphere(GLUquadric* q, double radius, int slices, int stacks) {
    if (slices > MaxDivisions) slices = MaxDivisions;
    if (stacks > MaxDivisions) stacks = MaxDivisions;
    if (slices < 2 || stacks < 1 || radius < 0.0) return report(q, GLU_INVALID_VALUE);

    const bool outside = q->orientation == GLU_OUTSIDE;
    const float sign = outside ? 1.0f : -1.0f;
    const bool smooth = q->normals == GLU_SMOOTH, flat = q->normals == GLU_FLAT;
    const bool tex = q->texture;

    // Slices: sin/cos of the vertex angles (positions and vertex normals) and of the face
    // centres (flat normals).
    Table sliceSin{}, sliceCos{}, faceSin{}, faceCos{};
    sliceTables(slices, 0.0, 1.0, sliceSin, sliceCos);
    sliceTables(slices, -0.5, 1.0, faceSin, faceCos);
    // Stacks: ring radius and height (radius sin phi, radius cos phi), the vertex normals'
    // sin/cos phi and the face-centre ones, phi = pi j / stacks, negated for GLU_INSIDE.
    Table ringR{}, ringZ{}, normR{}, normZ{}, faceR{}, faceZ{};
    for (int j = 0; j <= stacks; ++j) {
        const float phi = float(Pi * j / stacks);
        ringR[j] = float(radius * std::sin(double(phi)));
        ringZ[j] = float(radius * std::cos(double(phi)));
        normR[j] = sign * sinOf(phi);
        normZ[j] = sign * cosOf(phi);
        const float facePhi = float(Pi * (j - 0.5) / stacks);
        faceR[j] = sign * sinOf(facePhi);
        faceZ[j] = sign * cosOf(facePhi);
    }
    ringR[0] = ringR[stacks] = 0.0f;  // the poles are exact points

    auto vertexAt = [&](int i, int j) {
        glVertex3f(ringR[j] * sliceSin[i], ringR[j] * sliceCos[i], ringZ[j]);
    };
    auto vertexNormal = [&](int i, int j) {
        glNormal3f(sliceSin[i] * normR[j], sliceCos[i] * normR[j], normZ[j]);
    };
    auto texAt = [&](int i, int j) {
        if (tex) glTexCoord2f(1.0f - fraction(i, slices), 1.0f - fraction(j, stacks));
    };
    const bool anyNormals = smooth || flat;

    switch (q->drawStyle) {
        case GLU_FILL: {
            int firstBand = 0, endBand = stacks;
            if (!tex) {
                // Without texture coordinates the two polar caps are triangle fans around the
                // pole (texturing needs a different pole texcoord per triangle, so then the
                // caps are quad strips like every other band).
                firstBand = 1, endBand = stacks - 1;
                // The flat normal of the triangle between slices i-1 and i is given before
                // the vertex that closes it (fans provoke with their last vertex).
                auto flatNormal = [&](int i, int j) {
                    glNormal3f(faceSin[i] * faceR[j], faceCos[i] * faceR[j], faceZ[j]);
                };
                // North cap: pole (0, 0, radius), then ring 1.
                if (smooth) vertexNormal(0, 0);
                glBegin(GL_TRIANGLE_FAN);
                glVertex3f(0.0f, 0.0f, float(radius));
                for (int k = 0; k <= slices; ++k) {
                    const int i = outside ? slices - k : k;
                    if (smooth) vertexNormal(i, 1);
                    if (flat && outside && i != slices) flatNormal(i + 1, 1);
                    if (flat && !outside) flatNormal(i, 1);
                    vertexAt(i, 1);
                }
                glEnd();
                // South cap: pole (0, 0, -radius), then ring stacks - 1. libGLU gives the pole
                // normal from its vertex-normal slice table at index `stacks`; only its x and
                // y depend on that entry, scaled by sin(float(pi)) ~ -8.7e-8. Where
                // stacks > slices libGLU reads past the filled part of its table (undefined);
                // softgl then uses the slice angle of stacks mod slices.
                if (smooth) {
                    const int k = stacks % slices;
                    glNormal3f(sliceSin[k] * normR[stacks], sliceCos[k] * normR[stacks],
                               normZ[stacks]);
                }
                glBegin(GL_TRIANGLE_FAN);
                glVertex3f(0.0f, 0.0f, float(-radius));
                for (int k = 0; k <= slices; ++k) {
                    const int i = outside ? k : slices - k;
                    if (smooth) vertexNormal(i, stacks - 1);
                    if (flat && outside) flatNormal(i, stacks);
                    if (flat && !outside && i != slices) flatNormal(i + 1, stacks);
                    vertexAt(i, stacks - 1);
                }
                glEnd();
            }
            // Bands between rings j and j + 1 as quad strips; per slice the first vertex is
            // on ring j + 1 (GLU_OUTSIDE) or ring j (GLU_INSIDE). A flat normal (of the quad
            // that the pair closes) comes before the pair's second vertex.
            for (int j = firstBand; j < endBand; ++j) {
                const int first = outside ? j + 1 : j, second = outside ? j : j + 1;
                glBegin(GL_QUAD_STRIP);
                for (int i = 0; i <= slices; ++i) {
                    if (smooth) vertexNormal(i, first);
                    texAt(i, first);
                    vertexAt(i, first);
                    if (smooth) vertexNormal(i, second);
                    if (flat)
                        glNormal3f(faceSin[i] * faceR[j + 1], faceCos[i] * faceR[j + 1],
                                   faceZ[j + 1]);
                    texAt(i, second);
                    vertexAt(i, second);
                }
                glEnd();
            }
            break;
        }
        case GLU_POINT:
            // Every ring, poles included, one point per slice. GLU_FLAT points use the vertex
            // normals (libGLU reads an unfilled table there: undefined).
            glBegin(GL_POINTS);
            for (int j = 0; j <= stacks; ++j)
                for (int i = 0; i < slices; ++i) {
                    if (anyNormals) vertexNormal(i, j);
                    texAt(i, j);
                    vertexAt(i, j);
                }
            glEnd();
            break;
        case GLU_LINE:
        case GLU_SILHOUETTE: {
            // libGLU draws the silhouette of a sphere as the full wireframe: the inner rings
            // (latitudes), then one line per slice from pole to pole (longitudes). A flat
            // normal is that of the segment ending at the vertex (line strips provoke with
            // their last vertex): face-centre slice angle on a latitude, face-centre stack
            // angle on a longitude. (For GLU_SILHOUETTE + GLU_FLAT libGLU reads a table it
            // never filled, undefined; softgl gives it GLU_LINE's normals.)
            for (int j = 1; j < stacks; ++j) {
                glBegin(GL_LINE_STRIP);
                for (int i = 0; i <= slices; ++i) {
                    if (smooth) vertexNormal(i, j);
                    if (flat) glNormal3f(faceSin[i] * normR[j], faceCos[i] * normR[j], normZ[j]);
                    texAt(i, j);
                    vertexAt(i, j);
                }
                glEnd();
            }
            for (int i = 0; i < slices; ++i) {
                glBegin(GL_LINE_STRIP);
                for (int j = 0; j <= stacks; ++j) {
                    if (smooth) vertexNormal(i, j);
                    if (flat) glNormal3f(sliceSin[i] * faceR[j], sliceCos[i] * faceR[j], faceZ[j]);
                    texAt(i, j);
                    vertexAt(i, j);
                }
                glEnd();
            }
            break;
        }
        default:
            break;
    }
}

// ---- Cylinder ------------------------------------------------------------------------------

void cylinder(GLUquadric* q, double base, double top, double height, int slices, int stacks) {
    if (slices > MaxDivisions) slices = MaxDivisions;
    if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0)
        return report(q, GLU_INVALID_VALUE);
    // The side's slope: the normal is (height, base - top) / length in the (radial, z) plane.
    const float deltaRadius = float(base - top);
    const float length = float(std::sqrt(double(deltaRadius * deltaRadius) + height * height));
    if (length == 0.0f) return report(q, GLU_INVALID_VALUE);

    const bool outside = q->orientation == GLU_OUTSIDE;
    const bool smooth = q->normals == GLU_SMOOTH, flat = q->normals == GLU_FLAT;
    const bool tex = q->texture;
    // libGLU flips only the radial part of the normal for GLU_INSIDE, never its z.
    const float zNormal = deltaRadius / length;
    const float radial = float(height / double(length));
    const double radialSigned = outside ? double(radial) : -double(radial);

    Table sliceSin{}, sliceCos{}, normSin{}, normCos{}, faceSin{}, faceCos{};
    sliceTables(slices, 0.0, 1.0, sliceSin, sliceCos);
    sliceTables(slices, 0.0, radialSigned, normSin, normCos);
    sliceTables(slices, -0.5, radialSigned, faceSin, faceCos);

    auto ringZ = [&](int j) { return float(j * height / stacks); };
    auto ringR = [&](int j) { return float(base - double(deltaRadius * fraction(j, stacks))); };
    auto vertexAt = [&](int i, int j) {
        const float r = ringR(j);
        glVertex3f(r * sliceSin[i], r * sliceCos[i], ringZ(j));
    };
    auto texAt = [&](int i, int j) {
        if (tex) glTexCoord2f(1.0f - fraction(i, slices), fraction(j, stacks));
    };
    // The normal libGLU gives along a ring: the face normal for GLU_FLAT, else the vertex one.
    auto ringNormal = [&](int i) {
        if (flat) glNormal3f(faceSin[i], faceCos[i], zNormal);
        if (smooth) glNormal3f(normSin[i], normCos[i], zNormal);
    };
    auto ring = [&](int j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
            ringNormal(i);
            texAt(i, j);
            vertexAt(i, j);
        }
        glEnd();
    };
    const bool anyNormals = smooth || flat;

    switch (q->drawStyle) {
        case GLU_FILL:
            // One quad strip per stack; per slice the ring-j vertex first for GLU_OUTSIDE.
            // (A cone's apex stays a quad strip with degenerate quads, as in libGLU.)
            for (int j = 0; j < stacks; ++j) {
                const int first = outside ? j : j + 1, second = outside ? j + 1 : j;
                glBegin(GL_QUAD_STRIP);
                for (int i = 0; i <= slices; ++i) {
                    ringNormal(i);
                    texAt(i, first);
                    vertexAt(i, first);
                    texAt(i, second);
                    vertexAt(i, second);
                }
                glEnd();
            }
            break;
        case GLU_POINT:
            // Per slice the points of every ring; GLU_FLAT uses the vertex normals (libGLU
            // reads an unfilled table there: undefined).
            glBegin(GL_POINTS);
            for (int i = 0; i < slices; ++i) {
                if (anyNormals) glNormal3f(normSin[i], normCos[i], zNormal);
                for (int j = 0; j <= stacks; ++j) {
                    texAt(i, j);
                    vertexAt(i, j);
                }
            }
            glEnd();
            break;
        case GLU_LINE:
        case GLU_SILHOUETTE:
            // GLU_LINE: the inner rings, then what GLU_SILHOUETTE draws: the bottom and top
            // rings and one line per slice along the side. The side lines' normal is the
            // vertex normal with z = 0 (libGLU; for GLU_FLAT + GLU_SILHOUETTE it reads an
            // unfilled table: undefined).
            if (q->drawStyle == GLU_LINE)
                for (int j = 1; j < stacks; ++j) ring(j);
            ring(0);
            ring(stacks);
            for (int i = 0; i < slices; ++i) {
                if (anyNormals) glNormal3f(normSin[i], normCos[i], 0.0f);
                glBegin(GL_LINE_STRIP);
                for (int j = 0; j <= stacks; ++j) {
                    texAt(i, j);
                    vertexAt(i, j);
                }
                glEnd();
            }
            break;
        default:
            break;
    }
}

// ---- Disks ---------------------------------------------------------------------------------

void partialDisk(GLUquadric* q, double inner, double outer, int slices, int loops, double start,
                 double sweep) {
    if (slices > MaxDivisions) slices = MaxDivisions;
    if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer)
        return report(q, GLU_INVALID_VALUE);
    // libGLU's sweep handling: beyond +-360 means a full disk, a negative sweep runs from
    // start + sweep forwards.
    if (sweep < -360.0 || sweep > 360.0) sweep = 360.0;
    if (sweep < 0.0) {
        start += sweep;
        sweep = -sweep;
    }
    const bool full = sweep == 360.0;
    const int spokes = full ? slices : slices + 1;  // radial lines / point columns

    const bool outside = q->orientation == GLU_OUTSIDE;
    const bool tex = q->texture;
    const float deltaRadius = float(outer - inner);

    // Angles in radians from +y towards +x (start and sweep are degrees).
    Table sliceSin{}, sliceCos{};
    const float startRadians = float(start / 180.0 * Pi);
    for (int i = 0; i <= slices; ++i) {
        const float angle = float(double(startRadians) + ((Pi * sweep) / 180.0) * i / slices);
        sliceSin[i] = sinOf(angle);
        sliceCos[i] = cosOf(angle);
    }
    if (full) {
        sliceSin[slices] = sliceSin[0];
        sliceCos[slices] = sliceCos[0];
    }

    // The disk lies in z = 0 facing +z; one normal for all of it.
    if (q->normals == GLU_FLAT || q->normals == GLU_SMOOTH)
        glNormal3f(0.0f, 0.0f, outside ? 1.0f : -1.0f);

    // Loop j's radius runs from outer (j = 0) to inner (j = loops). Texture coordinates map
    // the outer circle onto the unit square's inscribed circle.
    auto loopR = [&](int j) { return float(outer - double(deltaRadius * fraction(j, loops))); };
    auto texR = [&](float r) { return float(double(r) / outer / 2); };
    auto point = [&](int i, float r, float t) {
        if (tex)
            glTexCoord2f(float(double(t * sliceSin[i]) + 0.5),
                         float(double(t * sliceCos[i]) + 0.5));
        glVertex3f(r * sliceSin[i], r * sliceCos[i], 0.0f);
    };
    auto circle = [&](int j) {
        const float r = loopR(j), t = texR(r);
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) point(i, r, t);
        glEnd();
    };
    auto spoke = [&](int i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= loops; ++j) {
            const float r = loopR(j);
            point(i, r, texR(r));
        }
        glEnd();
    };

    switch (q->drawStyle) {
        case GLU_FILL: {
            int bands = loops;
            if (inner == 0.0) {
                // The innermost loop is a fan around the centre; GLU_OUTSIDE walks it
                // backwards so that it faces +z.
                bands = loops - 1;
                glBegin(GL_TRIANGLE_FAN);
                if (tex) glTexCoord2f(0.5f, 0.5f);
                glVertex3f(0.0f, 0.0f, 0.0f);
                const float r = loopR(loops - 1), t = texR(r);
                for (int k = 0; k <= slices; ++k) point(outside ? slices - k : k, r, t);
                glEnd();
            }
            for (int j = 0; j < bands; ++j) {
                const float r0 = loopR(j), r1 = loopR(j + 1);
                const float t0 = texR(r0), t1 = texR(r1);
                glBegin(GL_QUAD_STRIP);
                for (int i = 0; i <= slices; ++i) {
                    if (outside) {
                        point(i, r0, t0);
                        point(i, r1, t1);
                    } else {
                        point(i, r1, t1);
                        point(i, r0, t0);
                    }
                }
                glEnd();
            }
            break;
        }
        case GLU_POINT:
            glBegin(GL_POINTS);
            for (int i = 0; i < spokes; ++i)
                for (int j = 0; j <= loops; ++j) {
                    const float r = loopR(j);
                    point(i, r, texR(r));
                }
            glEnd();
            break;
        case GLU_LINE:
            if (inner == outer) {
                // A zero-width ring: one circle, at radius inner (scaled in double, as
                // libGLU does here), texture coordinates on the full inscribed circle.
                glBegin(GL_LINE_STRIP);
                for (int i = 0; i <= slices; ++i) {
                    if (tex)
                        glTexCoord2f(float(double(sliceSin[i] / 2) + 0.5),
                                     float(double(sliceCos[i] / 2) + 0.5));
                    glVertex3f(float(inner * sliceSin[i]), float(inner * sliceCos[i]), 0.0f);
                }
                glEnd();
                break;
            }
            for (int j = 0; j <= loops; ++j) circle(j);
            for (int i = 0; i < spokes; ++i) spoke(i);
            break;
        case GLU_SILHOUETTE:
            // The outline: the two end spokes of a partial disk, then the outer and inner
            // circles (one, if they coincide).
            if (!full) {
                spoke(0);
                spoke(slices);
            }
            circle(0);
            if (inner != outer) circle(loops);
            break;
        default:
            break;
    }
}

}  // namespace

extern "C" {

GLUquadric* GLAPIENTRY gluNewQuadric(void) { return new (std::nothrow) GLUquadric; }

void GLAPIENTRY gluDeleteQuadric(GLUquadric* quad) { delete quad; }

void GLAPIENTRY gluQuadricCallback(GLUquadric* quad, GLenum which, _GLUfuncptr CallBackFunc) {
    if (!quad) return;
    // The callback is declared void(void) in <GL/glu.h>; GLU_ERROR's takes the error code.
    if (which == GLU_ERROR)
        quad->errorCallback = reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(CallBackFunc);
    else
        report(quad, GLU_INVALID_ENUM);
}

void GLAPIENTRY gluQuadricDrawStyle(GLUquadric* quad, GLenum draw) {
    if (!quad) return;
    if (draw == GLU_FILL || draw == GLU_LINE || draw == GLU_POINT || draw == GLU_SILHOUETTE)
        quad->drawStyle = draw;
    else
        report(quad, GLU_INVALID_ENUM);
}

void GLAPIENTRY gluQuadricNormals(GLUquadric* quad, GLenum normal) {
    if (!quad) return;
    if (normal == GLU_NONE || normal == GLU_FLAT || normal == GLU_SMOOTH)
        quad->normals = normal;
    else
        report(quad, GLU_INVALID_ENUM);
}

void GLAPIENTRY gluQuadricOrientation(GLUquadric* quad, GLenum orientation) {
    if (!quad) return;
    if (orientation == GLU_OUTSIDE || orientation == GLU_INSIDE)
        quad->orientation = orientation;
    else
        report(quad, GLU_INVALID_ENUM);
}

void GLAPIENTRY gluQuadricTexture(GLUquadric* quad, GLboolean texture) {
    if (quad) quad->texture = texture != GL_FALSE;
}

void GLAPIENTRY gluSphere(GLUquadric* quad, GLdouble radius, GLint slices, GLint stacks) {
    if (quad) sphere(quad, radius, slices, stacks);
}

void GLAPIENTRY gluCylinder(GLUquadric* quad, GLdouble base, GLdouble top, GLdouble height,
                            GLint slices, GLint stacks) {
    if (quad) cylinder(quad, base, top, height, slices, stacks);
}

void GLAPIENTRY gluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices,
                        GLint loops) {
    if (quad) partialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}

void GLAPIENTRY gluPartialDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices,
                               GLint loops, GLdouble start, GLdouble sweep) {
    if (quad) partialDisk(quad, inner, outer, slices, loops, start, sweep);
}

}  // extern "C"
