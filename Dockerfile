# The `spectra` command line on Debian 12, for the Kubernetes recipe (deploy/kubernetes) and any
# container engine: `docker build -t spectra .` from the repository's root.
#
# Built for a generic x86-64 (SPECTRA_NATIVE_ARCH=OFF): the image runs on whichever node the
# scheduler picks, and every node renders the same bits.
FROM debian:12 AS build
# The build packages of scripts/setup without its test tools (GoogleTest, clang, Slurm).
RUN apt-get update && apt-get install -y --no-install-recommends \
      build-essential cmake ninja-build pkg-config \
      libembree-dev libopenexr-dev libtbb-dev libpugixml-dev libtinyobjloader-dev \
      libpng-dev libjpeg-dev libstb-dev zlib1g-dev \
      libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc libssl-dev \
      libfreetype-dev nlohmann-json3-dev golang-google-grpc-dev \
    && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPECTRA_NATIVE_ARCH=OFF \
      -DSPECTRA_BUILD_TESTS=OFF -DSPECTRA_BUILD_BENCH=OFF \
    && cmake --build /build --target spectra

FROM debian:12-slim
# The shared libraries `spectra` links (ldd of the build, mapped to their Debian packages) and
# the contact sheet's font.
RUN apt-get update && apt-get install -y --no-install-recommends \
      libembree3-3 libopenexr-3-1-30 libimath-3-1-29 libtbb12 libpugixml1v5 libtinyobjloader2rc10 \
      libpng16-16 libjpeg62-turbo libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623 libre2-9 \
      libc-ares2 libssl3 libfreetype6 libbrotli1 fonts-dejavu-core \
    && rm -rf /var/lib/apt/lists/*
COPY --from=build /build/service/spectra /usr/local/bin/spectra
CMD ["spectra", "--help"]
