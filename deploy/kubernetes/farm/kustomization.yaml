# The standing farm: render servers, the address they connect to, and the
# volume scenes and images live on.
#   kubectl apply -k deploy/kubernetes/farm
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - data-pvc.yaml
  - dispatch-service.yaml
  - server-deployment.yaml
# CURVE encryption and authentication, required on a network address (create
# the Secret first, see docs/deploy.md). Without it the programs refuse to
# start unless given --insecure.
components:
  - ../curve-keys
