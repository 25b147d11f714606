// SRTM .hgt folders (API.md section 2): a folder named on the command line
// that holds .hgt files and no terrain.json is one geographic terrain.
//
// Each file is one SRTM tile named by its south-west corner (N36W085.hgt:
// latitude 36..37 N, longitude 85..84 W), a square grid of big-endian int16
// samples, row 0 the north edge, -32768 a void. 1 arc-second tiles are
// 3601 x 3601 samples, 3 arc-second ones 1201 x 1201 (told apart by the file
// size; all tiles of a folder must agree). Samples are pixel-is-point: the
// corner samples stand on whole degrees, and neighbouring tiles share their
// edge row/column, which is exactly the core's shared-edge rule (a
// disagreeing seam is a load error naming both files).
//
// The folder becomes the Manifest a terrain.json would have given:
//   name          the folder's name, lower-cased, every character other than
//                 a-z, 0-9 and '_' (each UTF-8 character) as '-', cut to 64
//                 characters ("My DEM_2" -> "my-dem_2")
//   geo           {"type": "geographic"}: local x = longitude, z = latitude
//   cell_spacing  1/3600 or 1/1200 degree
//   tiles         one tile slot per whole degree from the southern-most to the
//                 northern-most and the western-most to the eastern-most file;
//                 degrees without a file are holes
//   origin        lon/lat of sample (0, 0): the north-west corner of the grid
//   rows_run      "south"; raw i16be; height scale 1, offset 0, normalize
//                 false, nodata -32768
// and is loaded through LoadTerrain like any other manifest.
//
// Decisions where API.md is silent: only the folder's own files count (not
// sub-folders); the extension is matched case-insensitively (.hgt, .HGT);
// a name may carry a suffix after a dot (N36W085.SRTMGL1.hgt); other files in
// the folder are ignored; a grid crossing the antimeridian is not wrapped (E179
// and W180 tiles make a 360-degree-wide grid of holes). Thread safety:
// reentrant, no shared state.
#pragma once

#include <memory>
#include <string>

#include "core/status.h"
#include "core/terrain.h"
#include "io/manifest.h"

namespace terrain {

// True when `folder` is a folder holding at least one .hgt file.
bool HoldsHgtFiles(const std::string& folder);

// A terrain name from a file or folder name: lower-cased, every character
// a name cannot hold (other than a-z, 0-9, '_' and '-') as '-', at most 64
// characters. Empty for an empty
// input. (Shared by the .hgt folder and the GeoTIFF loaders.)
std::string TerrainNameFrom(const std::string& file_name);

// The Manifest of an .hgt folder; checks every file's name and size and the
// folder's name, reads no samples. Errors are one line naming the file.
Result<Manifest> HgtFolderManifest(const std::string& folder);

}  // namespace terrain
