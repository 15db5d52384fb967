// SPDX-License-Identifier: MIT
// OSMesaGetProcAddress knows exactly the entry points libsoftgl.so exports: every gl*, glu*
// and OSMesa* symbol `nm -D --defined-only` lists resolves to that symbol, and every other
// function the GL headers declare (the only names the table can hold: it compiles against
// them) resolves to NULL. A failure names the line to add to kProcs in src/gl/osmesa.cpp.
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

bool isEntryPointName(const std::string& s) {
    return s.rfind("gl", 0) == 0 || s.rfind("OSMesa", 0) == 0;
}

/// The gl*/glu*/OSMesa* symbols the library defines, from `nm -D --defined-only`.
std::set<std::string> exportedNames() {
    std::set<std::string> names;
    const std::string cmd = "nm -D --defined-only '" + std::string(SOFTGL_SHARED_LIB) + "'";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return names;
    char line[4096];
    while (std::fgets(line, sizeof line, p)) {
        std::istringstream in(line);
        std::string addr, type, name;
        if (in >> addr >> type >> name && isEntryPointName(name)) names.insert(name);
    }
    pclose(p);
    return names;
}

/// Function names declared in the GL headers.
std::set<std::string> declaredNames() {
    std::set<std::string> names;
    const std::regex decl(R"(\b((gl|glu|OSMesa)[A-Z][A-Za-z0-9_]*)\s*\()");
    for (const char* path : {SOFTGL_GL_H, SOFTGL_GLEXT_H, SOFTGL_GLU_H, SOFTGL_OSMESA_H}) {
        std::ifstream f(path);
        EXPECT_TRUE(f) << path;
        std::string line;
        while (std::getline(f, line))
            for (std::sregex_iterator it(line.begin(), line.end(), decl), end; it != end; ++it)
                names.insert((*it)[1]);
    }
    return names;
}

TEST(OSMesaGetProcAddress, EveryExportedEntryPointResolves) {
    const std::set<std::string> exported = exportedNames();
    ASSERT_GT(exported.size(), 200u) << "nm found too few symbols in " << SOFTGL_SHARED_LIB;
    EXPECT_TRUE(exported.count("OSMesaGetProcAddress"));
    for (const std::string& name : exported) {
        void* symbol = dlsym(RTLD_DEFAULT, name.c_str());
        EXPECT_NE(symbol, nullptr) << name;
        EXPECT_EQ(reinterpret_cast<void*>(OSMesaGetProcAddress(name.c_str())), symbol)
            << name << " is exported but unknown to OSMesaGetProcAddress: add SGL_PROC(" << name
            << ") to kProcs in src/gl/osmesa.cpp";
    }
}

TEST(OSMesaGetProcAddress, NothingElseResolves) {
    const std::set<std::string> exported = exportedNames();
    const std::set<std::string> declared = declaredNames();
    ASSERT_GT(declared.size(), 1000u);  // gl.h + glext.h + glu.h + osmesa.h
    for (const std::string& name : exported) EXPECT_TRUE(declared.count(name)) << name;
    for (const std::string& name : declared) {
        if (exported.count(name)) continue;
        EXPECT_EQ(OSMesaGetProcAddress(name.c_str()), nullptr)
            << name << " resolves but libsoftgl does not export it";
    }
}

}  // namespace
