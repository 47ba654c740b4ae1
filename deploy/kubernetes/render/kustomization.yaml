# One render: set the scene and output in dispatch-job.yaml, then
#   kubectl apply -k deploy/kubernetes/render
#   kubectl logs -f job/reyes-dispatch
# Render again: kubectl delete job reyes-dispatch, then apply again.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - dispatch-job.yaml
# CURVE encryption and authentication, required on a network address (create
# the Secret first, see docs/deploy.md). Without it the programs refuse to
# start unless given --insecure.
components:
  - ../curve-keys
