# The shared folder of a planned sweep (PLAN_DIR): the plan, the scene and the results. Every
# pod of the sweep mounts it at /plan, so it must be ReadWriteMany (NFS, CephFS, EFS, Filestore).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: spectra-plan
  labels:
    app.kubernetes.io/name: spectra
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 20Gi
