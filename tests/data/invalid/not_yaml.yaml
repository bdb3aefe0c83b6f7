blocks: [
  - name: x
