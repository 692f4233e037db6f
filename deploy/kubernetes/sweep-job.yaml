# One pod per task of the plan on the spectra-plan volume: an Indexed Job whose completion index
# ($JOB_COMPLETION_INDEX, which `spectra sweep run` reads) is the task. Set `completions` to the
# plan's task count ("tasks" in plan.json) and `parallelism` to the pods to run at once. A
# failed index is retried up to backoffLimitPerIndex times on its own; a retry skips the points
# already done.
apiVersion: batch/v1
kind: Job
metadata:
  name: spectra-sweep
  labels:
    app.kubernetes.io/name: spectra
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 4
  backoffLimitPerIndex: 2
  maxFailedIndexes: 8
  template:
    metadata:
      labels:
        app.kubernetes.io/name: spectra
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: spectra:latest
          command: ["spectra", "sweep", "run", "/plan"]
          args: ["-t", "2"]
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              memory: 4Gi
          volumeMounts:
            - name: plan
              mountPath: /plan
      volumes:
        - name: plan
          persistentVolumeClaim:
            claimName: spectra-plan
