# Envoy in front of the clayd replicas: consistent hashing (ring hash) on the
# `x-clay-session` header — the session id (any random string on
# CreateSession) — sends every RPC of a session to the same replica, so a
# session stays where it runs. When that replica dies or drains, the ring
# moves the key to another replica, which takes the session over from
# JetStream. A refusal naming the holder (UNAVAILABLE with `x-clay-holder`:
# the session was not touched) is retried on another host (deploy/README.md).
#
# TLS both ways. Clients reach Envoy over TLS (ALPN h2 for gRPC, http/1.1
# for gRPC-web and the viewer) with Envoy's public certificate; Envoy
# reaches clayd over TLS, checks clayd's certificate against the cluster's
# CA and its name, and presents its own client certificate (clayd requires
# one). The certificates come by SDS from files (k8s/envoy-sds.yaml, a
# ConfigMap mounted at /etc/envoy/sds) that name the mounted Secrets:
#   envoy-tls           /etc/envoy/tls/tls.{crt,key}   public certificate
#   envoy-clayd-client  /etc/envoy/clayd-client/tls.{crt,key}
#   clay-trust          /etc/envoy/clay-trust/ca.crt
# Envoy watches those directories, so a renewed Secret is used for new
# connections without a restart (static certificates would be read once).
static_resources:
  listeners:
    - name: grpc
      address: { socket_address: { address: 0.0.0.0, port_value: 8443 } }
      filter_chains:
        - transport_socket:
            name: envoy.transport_sockets.tls
            typed_config:
              "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.DownstreamTlsContext
              common_tls_context:
                alpn_protocols: [h2, http/1.1]
                tls_params: { tls_minimum_protocol_version: TLSv1_2 }
                tls_certificate_sds_secret_configs:
                  - name: envoy_tls
                    sds_config:
                      path_config_source:
                        path: /etc/envoy/sds/envoy-tls.yaml
                        watched_directory: { path: /etc/envoy/sds }
                      resource_api_version: V3
          filters:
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
      # TLS to every replica (the health checks too): clayd's certificate
      # must chain to clay-trust's CA and name the Service.
      transport_socket:
        name: envoy.transport_sockets.tls
        typed_config:
          "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.UpstreamTlsContext
          sni: clayd-replicas.default.svc.cluster.local
          common_tls_context:
            alpn_protocols: [h2]
            tls_certificate_sds_secret_configs:
              - name: envoy_clayd_client
                sds_config:
                  path_config_source:
                    path: /etc/envoy/sds/envoy-clayd-client.yaml
                    watched_directory: { path: /etc/envoy/sds }
                  resource_api_version: V3
            combined_validation_context:
              default_validation_context:
                match_typed_subject_alt_names:
                  - { san_type: DNS, matcher: { exact: clayd-replicas.default.svc.cluster.local } }
              validation_context_sds_secret_config:
                name: clay_trust
                sds_config:
                  path_config_source:
                    path: /etc/envoy/sds/clay-trust.yaml
                    watched_directory: { path: /etc/envoy/sds }
                  resource_api_version: V3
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
