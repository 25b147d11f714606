#include "io/terrain_loader.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>
#include <utility>

#include "io/geotiff.h"
#include "io/hgt_folder.h"
#include "io/tile_reader.h"
#include "platform/usable_cores.h"

namespace terrain {
namespace {

namespace fs = std::filesystem;

// Reads (or, with `probe`, checks the header of) every tile the manifest
// names, a few at a time on worker threads (decoding PNGs is CPU-bound).
// Results come back in the manifest's order, so the error reported is the
// first failing tile's whatever the scheduling. Tiles after a failed one are
// not read (their entries stay empty; callers stop at the first failure):
// a 2048 x 2048 grid with its first file missing answered in 20 s, not at once.
template <typename T, typename ReadFn>
std::vector<std::optional<Result<T>>> ForEachTile(const Manifest& m, ReadFn read) {
  const size_t n = m.tiles.size();
  std::vector<std::optional<Result<T>>> out(n);
  std::atomic<size_t> first_failed{n};
  auto read_one = [&](size_t i) {
    try {
      out[i].emplace(read(m.tiles[i]));
    } catch (const std::exception& e) {  // An exception must not escape a worker thread.
      out[i].emplace(Unavailable(m.tiles[i].path + ": " + e.what()));
    }
    if (!out[i]->ok()) {
      size_t seen = first_failed.load();
      while (i < seen && !first_failed.compare_exchange_weak(seen, i)) {
      }
    }
  };
  const size_t workers = std::min<size_t>({n, UsableCores(), 8});
  if (workers <= 1) {
    for (size_t i = 0; i < n && i < first_failed.load(); ++i) read_one(i);
    return out;
  }
  std::atomic<size_t> next{0};
  auto work = [&] {
    // Indices are taken in order, so every tile before the first failure is read.
    for (size_t i; (i = next.fetch_add(1)) < n && i < first_failed.load();) read_one(i);
  };
  std::vector<std::thread> threads;
  try {
    for (size_t t = 1; t < workers; ++t) threads.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer threads than asked for is still correct; the rest run here.
  }
  work();
  for (std::thread& t : threads) t.join();
  return out;
}

// A tile of a tiled manifest that is not tiles.size square.
Status TileSizeError(const Manifest& m, const std::string& path, int width, int height) {
  return InvalidArgument(path + ": tile is " + std::to_string(width) + " x " + std::to_string(height) +
                         " samples, expected " + std::to_string(m.tile_size) + " x " + std::to_string(m.tile_size) +
                         " (tiles.size in " + m.manifest_path + ")");
}

std::vector<std::optional<Result<Tile>>> ReadTiles(const Manifest& m) {
  return ForEachTile<Tile>(m, [&](const TileRef& t) -> Result<Tile> {
    if (m.tile_size > 0) {
      // The header first: a 1 KB PNG can claim 60 000 x 60 000 samples, and
      // decoding it to find out would take gigabytes.
      const Result<TileHeader> header = ProbeTile(t.path, m.raw);
      if (!header.ok()) return header.status();
      if (header->width != m.tile_size || header->height != m.tile_size) {
        return TileSizeError(m, t.path, header->width, header->height);
      }
    }
    return ReadTile(t.path, m.raw, m.rows_run_north);
  });
}

// The frame, encoding and triangulation of the manifest, once the layout is known.
void FinishSpec(const Manifest& m, SurfaceSpec* spec) {
  const int64_t rows = int64_t(spec->layout.tile_rows) * (spec->layout.tile_height - 1) + 1;
  const int64_t cols = int64_t(spec->layout.tile_cols) * (spec->layout.tile_width - 1) + 1;
  const double dx = m.spacing_x, dz = m.spacing_z;
  spec->frame.spacing_x = dx;
  spec->frame.spacing_z = dz;
  if (m.origin_x && m.origin_z) {
    // The manifest's origin is its sample (0, 0): the north-west sample when
    // rows run south, the south-west one when they run north.
    spec->frame.origin_x = *m.origin_x;
    spec->frame.origin_z = m.rows_run_north ? *m.origin_z + double(rows - 1) * dz : *m.origin_z;
  } else {
    // Centred as in the seed: origin_x = -width/2 makes the core's
    // (x - origin_x) bit-identical to the seed's (x + 0.5*width).
    spec->frame.origin_x = -(0.5 * (double(cols - 1) * dx));
    spec->frame.origin_z = +(0.5 * (double(rows - 1) * dz));
  }
  spec->encoding = m.encoding;
  spec->triangulation = m.triangulation;
  spec->rows_run_north = m.rows_run_north;
}

Result<std::shared_ptr<const Terrain>> MakeTerrain(const Manifest& m, Surface surface) {
  std::shared_ptr<const GeoFrame> frame;
  if (m.geo) {
    auto created = GeoFrame::Create(*m.geo);
    if (!created.ok()) return InvalidArgument(m.manifest_path + ": " + created.status().message());
    frame = std::move(created).value();
    if (frame->is_geographic()) {
      // x is longitude and z latitude: a grid past the poles (a tiepoint at
      // latitude 1000) would give lat/lon answers that are no place.
      const Bounds b = surface.bounds();
      constexpr double kSlack = 1e-9;
      if (b.min_z < -90 - kSlack || b.max_z > 90 + kSlack || b.min_x < -360 || b.max_x > 360) {
        return InvalidArgument(m.manifest_path + ": a geographic grid must lie within latitudes -90..90 and " +
                               "longitudes -360..360; this one covers latitudes " + std::to_string(b.min_z) +
                               ".." + std::to_string(b.max_z) + ", longitudes " + std::to_string(b.min_x) + ".." +
                               std::to_string(b.max_x));
      }
    }
  }
  return std::make_shared<const Terrain>(Terrain{m.name, m.manifest_path, std::move(surface), m.geo, std::move(frame)});
}

// Loads the lazy world's tiles on demand: mapped when the RAW bytes are the
// tile, else read with the same readers as the eager path.
class FileTileProvider final : public TileProvider {
 public:
  struct Source {
    std::string path;
    bool mapped = false;
  };
  FileTileProvider(std::vector<Source> sources, std::optional<RawFormat> raw, bool flip_rows)
      : sources_(std::move(sources)), raw_(std::move(raw)), flip_rows_(flip_rows) {}

  Result<Tile> Load(size_t i) const override {
    const Source& s = sources_[i];
    if (s.mapped) return MapRawTile(s.path, *raw_);
    return ReadTile(s.path, raw_, flip_rows_);
  }
  std::string TileLabel(size_t i) const override { return sources_[i].path; }
  bool MemoryMapped(size_t i) const override { return sources_[i].mapped; }

 private:
  std::vector<Source> sources_;
  std::optional<RawFormat> raw_;
  bool flip_rows_;
};

Result<std::shared_ptr<const Terrain>> LoadLazy(const Manifest& m, const LoadOptions& options) {
  std::vector<std::optional<Result<TileHeader>>> probed =
      ForEachTile<TileHeader>(m, [&](const TileRef& t) { return ProbeTile(t.path, m.raw); });
  const bool single_file = m.tile_size == 0;
  SurfaceSpec spec;
  spec.layout.tile_rows = single_file ? 1 : m.tile_rows;
  spec.layout.tile_cols = single_file ? 1 : m.tile_cols;
  spec.layout.tile_width = m.tile_size;
  spec.layout.tile_height = m.tile_size;
  const size_t slots = size_t(spec.layout.tile_rows) * size_t(spec.layout.tile_cols);
  std::vector<bool> present(slots, false);
  std::vector<FileTileProvider::Source> sources(slots);
  const TileHeader* first = nullptr;
  const std::string* first_path = nullptr;
  for (size_t i = 0; i < m.tiles.size(); ++i) {
    Result<TileHeader>& r = *probed[i];
    if (!r.ok()) return r.status();
    const TileHeader& h = *r;
    const TileRef& ref = m.tiles[i];
    if (single_file) {
      if (h.width < 2 || h.height < 2) {
        return InvalidArgument(ref.path + ": a terrain needs at least 2 x 2 samples, the file has " +
                               std::to_string(h.width) + " x " + std::to_string(h.height));
      }
      spec.layout.tile_width = h.width;
      spec.layout.tile_height = h.height;
    } else if (h.width != m.tile_size || h.height != m.tile_size) {
      return TileSizeError(m, ref.path, h.width, h.height);
    }
    if (first == nullptr) {
      first = &h;
      first_path = &ref.path;
    } else if (h.type != first->type) {
      return InvalidArgument(ref.path + ": tile holds " + SampleTypeName(h.type) + " samples but " + *first_path +
                             " holds " + SampleTypeName(first->type) +
                             "; all tiles of a terrain must share one sample type");
    }
    const int row = m.rows_run_north ? spec.layout.tile_rows - 1 - ref.row : ref.row;
    const size_t index = size_t(row) * size_t(spec.layout.tile_cols) + size_t(ref.col);
    present[index] = true;
    sources[index].path = ref.path;
    sources[index].mapped = IsRawPath(ref.path) && m.raw && RawIsMappable(*m.raw, m.rows_run_north);
  }
  FinishSpec(m, &spec);
  auto provider = std::make_shared<const FileTileProvider>(std::move(sources), m.raw, m.rows_run_north);
  Result<Surface> surface = Surface::CreateLazy(spec, first ? first->type : SampleType::kU16, std::move(present),
                                                std::move(provider), options.cache);
  if (!surface.ok()) return Status(surface.status().code(), m.manifest_path + ": " + surface.status().message());
  return MakeTerrain(m, std::move(surface).value());
}

}  // namespace

namespace {

// Tile paths come only from manifests and must stay inside the manifest's
// folder (lexically: "../" and absolute paths that leave it are refused),
// unless the manifest is trusted (--trust-manifests).
Status CheckTilesInsideFolder(const Manifest& m) {
  const std::filesystem::path folder = std::filesystem::path(m.manifest_path).parent_path().lexically_normal();
  for (const TileRef& t : m.tiles) {
    const std::filesystem::path rel = std::filesystem::path(t.path).lexically_normal().lexically_relative(folder);
    if (rel.empty() || *rel.begin() == "..") {
      return InvalidArgument(m.manifest_path + ": tile " + t.path + " is outside the manifest's folder " +
                             folder.string() + "; move it inside, or start the server with --trust-manifests");
    }
  }
  return Status::Ok();
}

}  // namespace

Result<std::shared_ptr<const Terrain>> LoadTerrain(const Manifest& m, const LoadOptions& options) {
  if (m.tiles.empty()) return InvalidArgument(m.manifest_path + ": no tiles");
  if (!options.trust_manifest_paths) TERRAIN_RETURN_IF_ERROR(CheckTilesInsideFolder(m));
  if (options.cache) return LoadLazy(m, options);
  std::vector<std::optional<Result<Tile>>> read = ReadTiles(m);

  const bool single_file = m.tile_size == 0;
  SurfaceSpec spec;
  spec.layout.tile_rows = single_file ? 1 : m.tile_rows;
  spec.layout.tile_cols = single_file ? 1 : m.tile_cols;
  spec.layout.tile_width = m.tile_size;
  spec.layout.tile_height = m.tile_size;

  std::vector<std::optional<Tile>> slots(size_t(spec.layout.tile_rows) * size_t(spec.layout.tile_cols));
  std::vector<std::string> labels;
  for (size_t i = 0; i < m.tiles.size(); ++i) {
    Result<Tile>& r = *read[i];
    if (!r.ok()) return r.status();
    Tile& tile = r.value();
    const TileRef& ref = m.tiles[i];
    if (single_file) {
      if (tile.width() < 2 || tile.height() < 2) {
        return InvalidArgument(ref.path + ": a terrain needs at least 2 x 2 samples, the file has " +
                               std::to_string(tile.width()) + " x " + std::to_string(tile.height()));
      }
      spec.layout.tile_width = tile.width();
      spec.layout.tile_height = tile.height();
    } else if (tile.width() != m.tile_size || tile.height() != m.tile_size) {
      return TileSizeError(m, ref.path, tile.width(), tile.height());
    }
    // With rows running north the manifest's tile row 0 is the southern-most;
    // the core counts tile rows from the north.
    const int row = m.rows_run_north ? spec.layout.tile_rows - 1 - ref.row : ref.row;
    labels.push_back(tile.label());
    slots[size_t(row) * size_t(spec.layout.tile_cols) + size_t(ref.col)] = std::move(tile);
  }

  FinishSpec(m, &spec);

  Result<Surface> surface = Surface::Create(spec, std::move(slots));
  if (!surface.ok()) {
    const Status& s = surface.status();
    const bool names_a_file = std::any_of(labels.begin(), labels.end(), [&](const std::string& label) {
      return s.message().find(label) != std::string::npos;
    });
    if (names_a_file) return s;
    return Status(s.code(), m.manifest_path + ": " + s.message());
  }
  return MakeTerrain(m, std::move(surface).value());
}

Result<std::vector<std::shared_ptr<const Terrain>>> LoadTerrains(const std::string& path, const LoadOptions& options) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return NotFound(path + ": no such file or folder");

  // Real DEMs without a manifest (hgt_folder.h, geotiff.h): a .tif/.tiff file
  // named directly, and a folder of .hgt files that has no terrain.json.
  auto one = [](Result<std::shared_ptr<const Terrain>> t) -> Result<std::vector<std::shared_ptr<const Terrain>>> {
    if (!t.ok()) return t.status();
    return std::vector<std::shared_ptr<const Terrain>>{std::move(t).value()};
  };
  std::vector<std::string> manifests;
  if (!fs::is_directory(st)) {
    if (IsGeoTiffPath(path)) {
      Result<Manifest> m = GeoTiffManifest(path);
      if (!m.ok()) return m.status();
      return one(LoadTerrain(*m, options));
    }
    manifests.push_back(path);
  } else if (fs::path here = fs::path(path) / "terrain.json"; fs::is_regular_file(here, ec)) {
    manifests.push_back(here.string());
  } else if (HoldsHgtFiles(path)) {
    Result<Manifest> m = HgtFolderManifest(path);
    if (!m.ok()) return m.status();
    return one(LoadTerrain(*m, options));
  } else {
    fs::directory_iterator it(path, ec);
    if (ec) return Unavailable(path + ": cannot list folder: " + ec.message());
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      if (ec) return Unavailable(path + ": cannot list folder: " + ec.message());
      fs::path candidate = it->path() / "terrain.json";
      if (it->is_directory(ec) && fs::is_regular_file(candidate, ec)) manifests.push_back(candidate.string());
    }
    if (manifests.empty()) return NotFound(path + ": no terrain.json here or in its sub-folders");
    std::sort(manifests.begin(), manifests.end());
  }

  std::vector<std::shared_ptr<const Terrain>> terrains;
  std::map<std::string, std::string> seen;  // name -> manifest path
  for (const std::string& manifest_path : manifests) {
    Result<Manifest> manifest = ReadManifest(manifest_path);
    if (!manifest.ok()) return manifest.status();
    if (auto [it, inserted] = seen.emplace(manifest->name, manifest_path); !inserted) {
      return InvalidArgument(manifest_path + ": terrain name \"" + manifest->name + "\" is already used by " +
                             it->second);
    }
    Result<std::shared_ptr<const Terrain>> terrain = LoadTerrain(*manifest, options);
    if (!terrain.ok()) return terrain.status();
    terrains.push_back(std::move(terrain).value());
  }
  return terrains;
}

}  // namespace terrain
