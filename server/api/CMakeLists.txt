# The HTTP layer: request parsing, handlers, the error table, metrics, and the
# one file that uses cpp-httplib.
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The OpenAPI document is a file in the repo, embedded verbatim in the binary.
set(OPENAPI_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OPENAPI_SOURCE})
file(READ ${OPENAPI_SOURCE} OPENAPI_JSON)
configure_file(openapi_embed.cc.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_embed.cc @ONLY)

add_library(terrain_api STATIC
  errors.cc
  compat_handlers.cc
  geometry_handlers.cc
  json_number.cc
  metrics.cc
  points_parser.cc
  preview_handlers.cc
  service.cc
  shortest_double.cc
  static_files.cc
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_embed.cc
)
add_library(terrain::api ALIAS terrain_api)
# terrain::platform is public: api/parallel.h asks it for the cores in its inline WorkerCores.
target_link_libraries(terrain_api PUBLIC terrain::core terrain::platform PRIVATE nlohmann_json::nlohmann_json terrain_warnings)
# The viewer (mesh export, hillshade PNGs, the static page): OpenImageIO writes
# the PNGs; the page's files are served from web/dist (env TERRAIN_WEB_DIR
# overrides it at run time).
target_link_libraries(terrain_api PRIVATE terrain_openimageio)
set_source_files_properties(static_files.cc PROPERTIES
  COMPILE_DEFINITIONS "TERRAIN_WEB_DIR=\"${PROJECT_SOURCE_DIR}/web/dist\"")

add_library(terrain_http STATIC http_server.cc connection_guard.cc)
add_library(terrain::http ALIAS terrain_http)
target_link_libraries(terrain_http PUBLIC terrain::api PRIVATE PkgConfig::HTTPLIB Threads::Threads terrain_warnings)

add_executable(terrain-server ${PROJECT_SOURCE_DIR}/server/main.cc)
target_link_libraries(terrain-server PRIVATE terrain::http terrain::io Threads::Threads terrain_warnings)
target_compile_definitions(terrain-server PRIVATE TERRAIN_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
