# CURVE encryption and authentication for servers and dispatcher: mounts the
# Secret netreyes-curve-keys at /etc/netreyes/keys and passes --curve-keys.
# The Secret holds the key directory's files (see the farm docs for the key
# layout):
#   kubectl create secret generic netreyes-curve-keys --from-file=/etc/netreyes/keys/
# Enable it with "components: [../curve-keys]" in farm/ and render/.
apiVersion: kustomize.config.k8s.io/v1alpha1
kind: Component
patches:
  - target:
      kind: Deployment
      name: reyes-server
    path: add-keys.yaml
  - target:
      kind: Job
      name: reyes-dispatch
    path: add-keys.yaml
