# The certificates Envoy (k8s/envoy.yaml) uses, as SDS resources read from
# files: mount this ConfigMap at /etc/envoy/sds, and the Secrets it names
# at the directories below. Each resource names the directory Envoy
# watches, where the kubelet swaps a renewed Secret in: new connections get
# the new certificate, existing ones go on.
apiVersion: v1
kind: ConfigMap
metadata:
  name: envoy-sds
data:
  # Envoy's public certificate (clients check it): the Secret `envoy-tls`
  # at /etc/envoy/tls.
  envoy-tls.yaml: |
    resources:
      - "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.Secret
        name: envoy_tls
        tls_certificate:
          certificate_chain: { filename: /etc/envoy/tls/tls.crt }
          private_key: { filename: /etc/envoy/tls/tls.key }
          watched_directory: { path: /etc/envoy/tls }
  # Envoy's client certificate towards clayd: the Secret
  # `envoy-clayd-client` at /etc/envoy/clayd-client.
  envoy-clayd-client.yaml: |
    resources:
      - "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.Secret
        name: envoy_clayd_client
        tls_certificate:
          certificate_chain: { filename: /etc/envoy/clayd-client/tls.crt }
          private_key: { filename: /etc/envoy/clayd-client/tls.key }
          watched_directory: { path: /etc/envoy/clayd-client }
  # The CA clayd's certificate must chain to: the Secret `clay-trust` at
  # /etc/envoy/clay-trust.
  clay-trust.yaml: |
    resources:
      - "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.Secret
        name: clay_trust
        validation_context:
          trusted_ca: { filename: /etc/envoy/clay-trust/ca.crt }
          watched_directory: { path: /etc/envoy/clay-trust }
