#include "socnav/planner/map_loader.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "socnav/planner/pgm_image.hpp"

namespace socnav::planner {
namespace {

// The grey map_saver writes for unknown space (p = 50/255).
constexpr std::uint32_t kUnknownGrey = 205;

using hal::Error;
using hal::ErrorCode;

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

void classify_pixels(const MapMetadata& m, std::uint32_t max_value, const std::uint16_t* pixels,
                     std::uint32_t width, std::uint32_t height, std::uint8_t* states) {
  const double scale = static_cast<double>(max_value);
  for (std::uint32_t r = 0; r < height; ++r) {
    const std::uint32_t j = height - 1 - r;  // the image's first row is the map's top
    for (std::uint32_t i = 0; i < width; ++i) {
      const double v = pixels[std::size_t{r} * width + i];
      PixelState s = PixelState::kUnknown;
      if (m.mode == MapMode::kRaw) {
        // Raw: the value is the occupancy 0..100; anything else is unknown.
        if (v <= 100.0) {
          s = v > 100.0 * m.occupied_thresh ? PixelState::kOccupied
              : v < 100.0 * m.free_thresh   ? PixelState::kFree
                                            : PixelState::kOccupied;
        }
      } else {
        const double p = m.negate ? v / scale : (scale - v) / scale;
        if (p > m.occupied_thresh) {
          s = PixelState::kOccupied;
        } else if (p < m.free_thresh) {
          s = PixelState::kFree;
        } else if (m.mode == MapMode::kScale) {
          const double middle = 0.5 * (m.free_thresh + m.occupied_thresh);
          s = p >= middle ? PixelState::kOccupied : PixelState::kFree;
        }
      }
      states[std::size_t{j} * width + i] = static_cast<std::uint8_t>(s);
    }
  }
}

hal::Result<LoadedMap> load_map(const char* yaml_path, const MapLoadOptions& options,
                                ObstacleMap& map, PlanningGrid& grid) {
  std::string yaml;
  if (!read_file(yaml_path, yaml)) {
    return Error::make(ErrorCode::kNotFound, "%s: cannot read the map file: %s", yaml_path,
                       std::strerror(errno));
  }
  auto metadata = parse_map_metadata(yaml, yaml_path);
  if (!metadata) return metadata.error();
  LoadedMap loaded;
  loaded.metadata = metadata.value();
  const MapMetadata& m = loaded.metadata;
  if (std::abs(m.origin_yaw_rad) > 1e-9) {
    return Error::make(ErrorCode::kInvalidArgument,
                       "%s: origin yaw %g: rotated maps are not supported (yaw must be 0)",
                       yaml_path, m.origin_yaw_rad);
  }

  // The image path is relative to the YAML file. Map files written on another machine often
  // carry that machine's absolute path: then the file of that name beside the YAML is used.
  std::string image(m.image.view());
  if (image[0] != '/') image = directory_of(yaml_path) + "/" + image;
  if (!exists(image) && m.image.view()[0] == '/') {
    const std::string beside = directory_of(yaml_path) + "/" + base_name(image);
    if (!exists(beside)) {
      return Error::make(ErrorCode::kNotFound,
                         "%s: image: neither '%s' nor '%s' beside the YAML exists", yaml_path,
                         m.image.c_str(), beside.c_str());
    }
    image = beside;
    loaded.image_path_rewritten = true;
  }
  loaded.image_path.assign(image);
  std::string bytes;
  if (!read_file(image, bytes)) {
    return Error::make(ErrorCode::kNotFound, "%s: image: cannot read '%s': %s", yaml_path,
                       image.c_str(), std::strerror(errno));
  }
  GreyImage pgm;
  if (hal::Status decoded = decode_pgm(bytes, image.c_str(), ObstacleMap::kMaxPixels, pgm);
      !decoded) {
    return decoded.error();
  }
  if (pgm.width > ObstacleMap::kMaxSide || pgm.height > ObstacleMap::kMaxSide) {
    return Error::make(ErrorCode::kCapacity, "%s: %ux%u pixels; at most %ux%u: downsample it",
                       image.c_str(), pgm.width, pgm.height, ObstacleMap::kMaxSide,
                       ObstacleMap::kMaxSide);
  }
  std::vector<std::uint8_t> states(std::size_t{pgm.width} * pgm.height);
  classify_pixels(m, pgm.max_value, pgm.pixels.data(), pgm.width, pgm.height, states.data());
  loaded.width = pgm.width;
  loaded.height = pgm.height;
  // classify_pixels flips the rows (row 0 at the bottom): count by index, which needs no order.
  for (std::size_t k = 0; k < states.size(); ++k) {
    const std::uint8_t s = states[k];
    loaded.occupied_pixels += s == static_cast<std::uint8_t>(PixelState::kOccupied) ? 1 : 0;
    loaded.unknown_pixels += s == static_cast<std::uint8_t>(PixelState::kUnknown) ? 1 : 0;
  }
  if (pgm.max_value == 255 && m.mode != MapMode::kRaw) {
    for (std::uint32_t row = 0; row < pgm.height; ++row) {
      const std::size_t bottom_up = std::size_t{pgm.height - 1 - row} * pgm.width;
      for (std::uint32_t i = 0; i < pgm.width; ++i) {
        loaded.unknown_grey_read_free +=
            pgm.pixels[std::size_t{row} * pgm.width + i] == kUnknownGrey &&
                    states[bottom_up + i] == static_cast<std::uint8_t>(PixelState::kFree)
                ? 1
                : 0;
      }
    }
  }
  if (hal::Status s =
          map.assign(pgm.width, pgm.height, m.resolution_m, m.origin_x_m, m.origin_y_m, states);
      !s) {
    return s.error();
  }
  map.inflate(options.robot_radius_m, options.speck_max_pixels);
  loaded.speck_max_pixels = options.speck_max_pixels;
  loaded.specks = map.specks();
  loaded.speck_pixels = map.speck_pixels();
  if (hal::Status s = grid.build(map, options.planning_resolution_m); !s) return s.error();
  return loaded;
}

hal::FixedString<1024> describe_map(const LoadedMap& loaded) {
  const double pixels = static_cast<double>(loaded.width) * loaded.height;
  const double occupied = 100.0 * loaded.occupied_pixels / pixels;
  const double unknown = 100.0 * loaded.unknown_pixels / pixels;
  const double r = loaded.metadata.resolution_m;
  hal::FixedString<1024> line;
  char warning[256] = "";
  if (loaded.unknown_grey_read_free > 0) {
    std::snprintf(warning, sizeof warning,
                  "; warning: %u pixels of the unknown grey %u read as free (free_thresh %g is "
                  "above 50/255), so unknown space is planned through",
                  loaded.unknown_grey_read_free, kUnknownGrey, loaded.metadata.free_thresh);
  }
  char specks[128] = "";
  if (loaded.speck_max_pixels > 0) {
    std::snprintf(specks, sizeof specks,
                  "; %u specks of up to %u pixels (%u in all) not planned round", loaded.specks,
                  loaded.speck_max_pixels, loaded.speck_pixels);
  }
  line.format(
      "%s: %ux%u pixels of %.3f m (%.1f x %.1f m): %.1f %% free, %.1f %% occupied, %.1f %% "
      "unknown%s%s",
      loaded.image_path.c_str(), loaded.width, loaded.height, r, loaded.width * r,
      loaded.height * r, 100.0 - occupied - unknown, occupied, unknown, specks, warning);
  return line;
}

}  // namespace socnav::planner
