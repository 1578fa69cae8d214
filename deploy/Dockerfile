# clayd: multi-stage build, non-root runtime.
# Build from the repository root:  docker build -f deploy/Dockerfile -t clayd .
FROM rust:1.95-bookworm AS build
WORKDIR /src
COPY . .
# protox compiles the .proto in-process: no protoc needed.
RUN cargo build --release -p clay-server --bin clayd -p clay-cli --bin clay

FROM debian:bookworm-slim
RUN useradd --system --uid 10001 --no-create-home clayd
COPY --from=build /src/target/release/clayd /usr/local/bin/clayd
COPY --from=build /src/target/release/clay /usr/local/bin/clay
USER 10001
ENV CLAYD_ADDR=0.0.0.0:50051 \
    CLAYD_METRICS_ADDR=0.0.0.0:9090 \
    CLAYD_LOG=info
EXPOSE 50051 9090
ENTRYPOINT ["/usr/local/bin/clayd"]
