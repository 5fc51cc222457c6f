#include "scene/elevation_image.h"

#include <cstring>
#include <string>

#include <osg/Image>
#include <osgDB/ReadFile>

#include "fdm/file_error.h"

namespace flightsim::scene {
namespace {

// What an image is, for the error: "8-bit luminance", "8-bit RGB", ...
std::string described(const osg::Image& img) {
  const GLenum f = img.getPixelFormat();
  const std::string format = f == GL_LUMINANCE ? "grey" : f == GL_LUMINANCE_ALPHA ? "grey with alpha"
                             : f == GL_RGB     ? "RGB"
                             : f == GL_RGBA    ? "RGBA"
                                               : "colour";
  const GLenum t = img.getDataType();
  const std::string depth = t == GL_UNSIGNED_BYTE ? "8-bit" : t == GL_UNSIGNED_SHORT ? "16-bit" : "non-integer";
  return depth + " " + format + (img.r() != 1 ? " 3-D" : "") + " image";
}

}  // namespace

fdm::ElevationImage read_elevation_image(const std::filesystem::path& file) {
  const osg::ref_ptr<osg::Image> img = osgDB::readImageFile(file.string());
  if (!img) throw fdm::FileError(file, 0, "", "an image OSG can read (16-bit grey PNG)", "none it can read");
  if (img->getPixelFormat() != GL_LUMINANCE || img->getDataType() != GL_UNSIGNED_SHORT || img->r() != 1)
    throw fdm::FileError(file, 0, "", "a 16-bit grey image", "an " + described(*img));
  fdm::ElevationImage out;
  out.width = img->s();
  out.height = img->t();
  out.samples.resize(static_cast<std::size_t>(out.width) * out.height);
  // OSG's rows run bottom to top (its image readers flip the file's top-first rows): south first.
  for (int r = 0; r < out.height; ++r)
    std::memcpy(&out.samples[static_cast<std::size_t>(r) * out.width], img->data(0, r),
                static_cast<std::size_t>(out.width) * sizeof(std::uint16_t));
  return out;
}

fdm::ScenarioOptions scenario_options_with_images() {
  fdm::ScenarioOptions o;
  o.decode_elevation_image = read_elevation_image;
  return o;
}

}  // namespace flightsim::scene
