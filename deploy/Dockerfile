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
# Bound to 0.0.0.0, clayd refuses to start unless CLAYD_CREATE_TOKENS names
# the create keys' file or CLAYD_OPEN=true says to run open; give it
# CLAYD_TLS_CERT/CLAYD_TLS_KEY for TLS (deploy/README.md, docs/SECURITY.md).
ENV CLAYD_ADDR=0.0.0.0:50051 \
    CLAYD_METRICS_ADDR=0.0.0.0:9090 \
    CLAYD_LOG=info \
    CLAYD_DATA_DIR=/var/lib/clayd
# Sessions (operation log, snapshots) live here: mount a volume to keep them.
VOLUME /var/lib/clayd
# 8081: the plaintext health port, when CLAYD_HEALTH_ADDR=0.0.0.0:8081.
EXPOSE 50051 9090 8081
ENTRYPOINT ["/usr/local/bin/clayd"]
