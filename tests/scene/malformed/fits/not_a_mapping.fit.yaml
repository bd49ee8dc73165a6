- name: malformed
  scene: ../../../../scenes/paper.yaml
