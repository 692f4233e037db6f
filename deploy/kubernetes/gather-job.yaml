# Gathers the sweep once spectra-sweep has completed: /plan/out gets what `spectra submit`
# writes. When points are missing the pod fails, and its log names the indices to run again.
apiVersion: batch/v1
kind: Job
metadata:
  name: spectra-gather
  labels:
    app.kubernetes.io/name: spectra
spec:
  backoffLimit: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: spectra
    spec:
      restartPolicy: Never
      containers:
        - name: gather
          image: spectra:latest
          command: ["spectra", "sweep", "gather", "/plan", "-o", "/plan/out"]
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
          volumeMounts:
            - name: plan
              mountPath: /plan
      volumes:
        - name: plan
          persistentVolumeClaim:
            claimName: spectra-plan
