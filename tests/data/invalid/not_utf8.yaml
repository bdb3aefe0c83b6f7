blocks:
- name: ÿþ
