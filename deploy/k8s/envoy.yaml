# Envoy in front of the clayd replicas: consistent hashing (ring hash) on the
# `x-clay-session` header — the session id (any random string on
# CreateSession) — sends every RPC of a session to the same replica, so a
# session stays where it runs. When that replica dies or drains, the ring
# moves the key to another replica, which takes the session over from
# JetStream. A refusal naming the holder (UNAVAILABLE with `x-clay-holder`:
# the session was not touched) is retried on another host (deploy/README.md).
static_resources:
  listeners:
    - name: grpc
      address: { socket_address: { address: 0.0.0.0, port_value: 8080 } }
      filter_chains:
        - filters:
            - name: envoy.filters.network.http_connection_manager
              typed_config:
                "@type": type.googleapis.com/envoy.extensions.filters.network.http_connection_manager.v3.HttpConnectionManager
                stat_prefix: clay
                codec_type: AUTO
                route_config:
                  virtual_hosts:
                    - name: clay
                      domains: ["*"]
                      routes:
                        - match: { prefix: "/" }
                          route:
                            cluster: clayd
                            timeout: 0s   # streams are long-lived
                            hash_policy:
                              - header: { header_name: x-clay-session }
                            retry_policy:
                              # Only refusals that say nothing was applied:
                              # the replica named another holder.
                              retry_on: retriable-headers
                              retriable_headers:
                                - { name: x-clay-holder, present_match: true }
                              num_retries: 3
                              per_try_timeout: 10s
                              retry_back_off: { base_interval: 0.25s, max_interval: 2s }
                              retry_host_predicate:
                                - name: envoy.retry_host_predicates.previous_hosts
                                  typed_config:
                                    "@type": type.googleapis.com/envoy.extensions.retry.host.previous_hosts.v3.PreviousHostsPredicate
                              host_selection_retry_max_attempts: 3
                http_filters:
                  - name: envoy.filters.http.grpc_web
                    typed_config: { "@type": type.googleapis.com/envoy.extensions.filters.http.grpc_web.v3.GrpcWeb }
                  - name: envoy.filters.http.router
                    typed_config: { "@type": type.googleapis.com/envoy.extensions.filters.http.router.v3.Router }
  clusters:
    - name: clayd
      type: STRICT_DNS
      lb_policy: RING_HASH
      typed_extension_protocol_options:
        envoy.extensions.upstreams.http.v3.HttpProtocolOptions:
          "@type": type.googleapis.com/envoy.extensions.upstreams.http.v3.HttpProtocolOptions
          explicit_http_config: { http2_protocol_options: {} }
      health_checks:
        - timeout: 1s
          interval: 5s
          unhealthy_threshold: 2
          healthy_threshold: 1
          grpc_health_check: { service_name: clay.v1.Clay }
      load_assignment:
        cluster_name: clayd
        endpoints:
          - lb_endpoints:
              - endpoint: { address: { socket_address: { address: clayd-replicas, port_value: 50051 } } }
