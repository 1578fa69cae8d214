# `npm run generate`: the clay.v1 client types from ../proto into src/gen/.
version: v2
plugins:
  - local: protoc-gen-es
    out: src/gen
    opt:
      - target=ts
