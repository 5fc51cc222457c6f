#include "scene/shader_library.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <osg/Shader>

namespace flightsim::scene {
namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw ShaderError(p.string() + ": cannot read the shader file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ShaderLibrary::ShaderLibrary(std::filesystem::path dir) : dir_(std::move(dir)), common_(read_file(dir_ / "common.glsl")) {}

// Source string 1 is common.glsl, source string 2 the stage's own file (its line 1 is #version).
std::string ShaderLibrary::source(const std::string& file) const {
  const std::string text = read_file(dir_ / file);
  const auto eol = text.find('\n');
  if (text.rfind("#version", 0) != 0 || eol == std::string::npos)
    throw ShaderError((dir_ / file).string() + ":1: expected a #version line first");
  // Before GLSL 3.30, "#line n" numbers the NEXT line n + 1 (GLSL 1.20 spec, 3.3); from 3.30 on, n.
  const int version = std::atoi(text.c_str() + 8);
  const int bump = version < 330 ? 1 : 0;
  return text.substr(0, eol + 1) + "#line " + std::to_string(1 - bump) + " 1\n" + common_ + "\n#line " +
         std::to_string(2 - bump) + " 2\n" + text.substr(eol + 1);
}

osg::ref_ptr<osg::Program> ShaderLibrary::program(const std::string& name) {
  auto it = programs_.find(name);
  if (it != programs_.end()) return it->second;
  osg::ref_ptr<osg::Program> p = new osg::Program;
  p->setName(name);
  p->addShader(new osg::Shader(osg::Shader::VERTEX, source(name + ".vert")));
  p->addShader(new osg::Shader(osg::Shader::FRAGMENT, source(name + ".frag")));
  programs_[name] = p;
  return p;
}

std::string ShaderLibrary::explain(const std::string& name, const std::string& log, const std::string& stage) const {
  std::istringstream in(log);
  std::string line, out;
  for (; std::getline(in, line);) {
    // Mesa: "SOURCE:LINE(COLUMN): message".
    int source = 0, number = 0, column = 0, used = 0;
    if (std::sscanf(line.c_str(), " %d:%d(%d): %n", &source, &number, &column, &used) == 3 && used > 0) {
      const std::string file = source == 1 ? "common.glsl" : name + "." + stage;
      out += (dir_ / file).string() + ":" + std::to_string(number) + ": " + line.substr(used) + "\n";
    } else if (!line.empty()) {
      out += (dir_ / (name + "." + stage)).string() + ": " + line + "\n";
    }
  }
  return out;
}

void ShaderLibrary::check(osg::State& state) const {
  std::string errors;
  for (const auto& [name, program] : programs_) {
    program->compileGLObjects(state);
    const osg::Program::PerContextProgram* pcp = program->getPCP(state);
    if (pcp && pcp->isLinked()) continue;
    std::string these;
    for (unsigned i = 0; i < program->getNumShaders(); ++i) {
      const osg::Shader* sh = program->getShader(i);
      const osg::Shader::PerContextShader* pcs = sh->getPCS(state);
      std::string log;
      if (pcs && !pcs->isCompiled() && pcs->getInfoLog(log))
        these += explain(name, log, sh->getType() == osg::Shader::VERTEX ? "vert" : "frag");
    }
    std::string link_log;
    if (these.empty() && pcp && pcp->getInfoLog(link_log) && !link_log.empty())
      these = (dir_ / name).string() + ": link failed: " + link_log + "\n";
    if (these.empty()) these = (dir_ / name).string() + ": program did not link (no log)\n";
    errors += these;
  }
  if (!errors.empty()) throw ShaderError("shader compile errors:\n" + errors);
}

}  // namespace flightsim::scene
