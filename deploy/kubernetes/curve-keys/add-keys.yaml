# JSON patch for the first container of a pod template (servers and dispatcher).
- op: add
  path: /spec/template/spec/volumes/-
  value:
    name: curve-keys
    secret:
      secretName: netreyes-curve-keys
      defaultMode: 0440
- op: add
  path: /spec/template/spec/containers/0/volumeMounts/-
  value:
    name: curve-keys
    mountPath: /etc/netreyes/keys
    readOnly: true
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: --curve-keys
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: /etc/netreyes/keys
