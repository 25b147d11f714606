# syntax=docker/dockerfile:1
# terrain-server image: build on Debian 12 (bookworm), run on bookworm-slim with only the shared
# libraries the binary links. Build from the repository root:
#
#   docker build -f docker/Dockerfile -t terrain-server:local .
#   docker run --rm -p 8080:8080 terrain-server:local
#
# No Docker engine runs on the project's machines: this file has not been built there. See
# docker/README.md for what was checked without one and how.

############################################################################ build
FROM debian:bookworm AS build

# The very packages the project builds with: scripts/install-deps.sh itself (compiler, CMake,
# Ninja, OpenImageIO, cpp-httplib, nlohmann-json, GeographicLib, libgeotiff, libtiff, ...).
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN /tmp/install-deps.sh && rm -rf /var/lib/apt/lists/*

WORKDIR /src
# Only what the configure and the server's build read (tests and benchmarks are switched off
# below; client/ is configured, not built, but CMake needs its sources to exist).
COPY CMakeLists.txt ./
COPY server/ server/
COPY client/ client/
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
          -DTERRAIN_BUILD_TESTS=OFF -DTERRAIN_BUILD_BENCH=OFF \
 && cmake --build build --target terrain-server -j "$(nproc)" \
 && strip build/bin/terrain-server \
 && build/bin/terrain-server --help >/dev/null

############################################################################ runtime
FROM debian:bookworm-slim AS runtime

# The packages of the binary's direct shared libraries (objdump -p | NEEDED -> dpkg -S), which
# pull in the rest (OpenImageIO's codecs). libstdc++6, libgcc-s1 and libc6 are in the base
# image. curl is for the HEALTHCHECK only; its libcurl4 is already in OpenImageIO's closure.
# docker/check-runtime-deps.sh checks this list against the built binary.
# runtime-packages-begin
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libcpp-httplib0.11 \
      libgeographiclib23 \
      libgeotiff5 \
      libopenimageio2.4 \
      libtiff6 \
      curl \
 && rm -rf /var/lib/apt/lists/*
# runtime-packages-end

# A system user without a home or a shell; numeric so that runAsNonRoot can check it.
RUN groupadd --system --gid 10001 terrain \
 && useradd --system --uid 10001 --gid terrain --no-create-home --home-dir /nonexistent \
            --shell /usr/sbin/nologin terrain

COPY --from=build /src/build/bin/terrain-server /usr/local/bin/terrain-server
# The sample terrain (data/README.md), owned by root and read-only to the server. Mount your
# own tiles over /data (read-only) to serve them instead.
COPY data/ /data/
# The viewer served at / (README "Viewer"): the built bundle, committed in web/dist, so no npm.
COPY web/dist/ /usr/share/terrain/web/
ENV TERRAIN_WEB_DIR=/usr/share/terrain/web

USER 10001:10001
# With flags but no terrain named, the server serves $TERRAIN_DATA_DIR.
ENV TERRAIN_DATA_DIR=/data
EXPOSE 8080
# SIGTERM (Docker's default stop signal) stops it gracefully: requests in flight finish.
STOPSIGNAL SIGTERM
# Every tile is loaded before the server listens: 300 s of start, as the Kubernetes startup probe.
HEALTHCHECK --interval=10s --timeout=3s --start-period=300s --retries=3 \
  CMD ["curl", "-fsS", "--max-time", "2", "-o", "/dev/null", "http://127.0.0.1:8080/healthz"]
ENTRYPOINT ["terrain-server", "--host", "0.0.0.0", "--port", "8080"]
CMD ["/data"]
