# fleetmap on Debian 12, installed with the same dependency script the README and CI use.
# Build: docker build -f docker/Dockerfile -t fleetmap .
# (The multi-robot compose file arrives with the DDS service, issue 4.)
FROM debian:12
WORKDIR /opt/fleetmap
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake --preset release -DFLEETMAP_BUILD_TESTS=OFF && cmake --build --preset release --target fleetmap
ENV PATH=/opt/fleetmap/build/release/tools/fleetmap:$PATH
ENTRYPOINT ["fleetmap"]
CMD ["--help"]
