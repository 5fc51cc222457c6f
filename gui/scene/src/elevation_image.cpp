#include "scene/elevation_image.h"

#include <cstring>
#include <string>

#include <osg/Image>
#include <osgDB/ReadFile>

#include "fdm/file_error.h"

namespace flightsim::scene {

fdm::ElevationImage read_elevation_image(const std::filesystem::path& file) {
  const osg::ref_ptr<osg::Image> img = osgDB::readImageFile(file.string());
  if (!img) throw fdm::FileError(file, 0, "", "an image OSG can read (16-bit grey PNG)", "none it can read");
  if (img->getPixelFormat() != GL_LUMINANCE || img->getDataType() != GL_UNSIGNED_SHORT || img->r() != 1)
    throw fdm::FileError(file, 0, "", "a 16-bit grey image",
                         "pixel format 0x" + std::to_string(img->getPixelFormat()) + ", data type 0x" +
                             std::to_string(img->getDataType()) + " (an 8-bit or colour image?)");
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
