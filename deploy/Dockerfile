# clayd: multi-stage build, non-root runtime.
# Build from the repository root:  docker build -f deploy/Dockerfile -t clayd .
FROM rust:1.95-bookworm AS build
WORKDIR /src
COPY . .
# protox compiles the .proto in-process: no protoc needed.
RUN cargo build --release -p clay-server --bin clayd -p clay-cli --bin clay

FROM debian:bookworm-slim
RUN useradd --system --uid 10001 --no-create-home clayd \
 && mkdir -p /var/lib/clayd && chown 10001 /var/lib/clayd
COPY --from=build /src/target/release/clayd /usr/local/bin/clayd
COPY --from=build /src/target/release/clay /usr/local/bin/clay
USER 10001
ENV CLAYD_ADDR=0.0.0.0:50051 \
    CLAYD_METRICS_ADDR=0.0.0.0:9090 \
    CLAYD_LOG=info \
    CLAYD_DATA_DIR=/var/lib/clayd
# Sessions (operation log, snapshots) live here: mount a volume to keep them.
VOLUME /var/lib/clayd
EXPOSE 50051 9090
ENTRYPOINT ["/usr/local/bin/clayd"]
