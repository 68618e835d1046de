#pragma once

#include <string>

#include <polarscan/slam/occupancy_grid.h>

namespace polarscan {
namespace slam {

/** \brief Writes the grid's image (OccupancyGrid::image) as a binary PGM (P5) (target polarscan::slam_io).
  * \throws std::runtime_error naming `path` when it cannot be written. */
void writeMapPgm(const std::string& path, const OccupancyGrid& grid);

/** \brief Writes the ROS map_server YAML beside an image: `image` (as given, relative to the YAML),
  * resolution, origin [x, y, 0] of the lower left pixel, negate 0, occupied_thresh 0.65, free_thresh 0.196.
  * \throws std::runtime_error naming `path` when it cannot be written. */
void writeMapYaml(const std::string& path, const std::string& image, const OccupancyGrid& grid);

/** \brief Writes the grid's image as an 8-bit greyscale PNG (zlib). \throws std::runtime_error naming `path`. */
void writeMapPng(const std::string& path, const OccupancyGrid& grid);

}  // namespace slam
}  // namespace polarscan
