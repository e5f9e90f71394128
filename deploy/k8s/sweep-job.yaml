# A wishbone design study as a Kubernetes Indexed Job: 8 completions, each
# pod computing one shard. `wishbone sweep` reads its index from
# JOB_COMPLETION_INDEX (set by Kubernetes for Indexed Jobs); --shard-count
# must equal `completions`. The shards land on the volume `out` (a
# ReadWriteMany claim named wishbone-sweep); merge them afterwards with
#
#   wishbone merge /out/sweep.parquet /out/part-*.parquet
#
# The image is built from deploy/container/Containerfile:
#
#   podman build -t wishbone:latest -f deploy/container/Containerfile .
#
# push it where the cluster pulls from and put that name in `image:`.
# The study's size: WISHBONE_LHS below (the command line reads it).
apiVersion: batch/v1
kind: Job
metadata:
  name: wishbone-sweep
spec:
  completions: 8
  parallelism: 8
  completionMode: Indexed
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: sweep
          image: wishbone:latest
          env:
            - name: WISHBONE_LHS
              value: "100000"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              wishbone sweep scenes/thesis.toml
              --vary quarter_car.spring_rate_n_per_m=1.5e5:6e5
              --vary damping.a1_per_s=0.5:8
              --vary quarter_car.body_mass_kg=600:900
              --lhs ${WISHBONE_LHS} --seed 1
              --pareto comfort.rigid.80kmh.a_w_m_s2,comfort.rigid.80kmh.tire_load_rms_ratio
              --threads 4
              --shard-count 8
              --out /out/part-${JOB_COMPLETION_INDEX}.parquet
          resources:
            requests:
              cpu: "4"
              memory: 1Gi
            limits:
              memory: 1Gi
          volumeMounts:
            - name: out
              mountPath: /out
      volumes:
        - name: out
          persistentVolumeClaim:
            claimName: wishbone-sweep
