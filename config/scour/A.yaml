# Breakwater scour case A (h = 0, no countermeasure): a caisson on a saturated sand mound, overtopped
# while a head difference h drives seepage through the mound (the scour issue).  The scene is
# built by scoursph.scene.breakwater.scour_scene from the keys below; every other key is a
# default of the scour-case schema (python/scoursph/schemas/scour_case.schema.yaml) and may be set here or with
# --set scour.<key>=...  Run: python -m scoursph run config/scour/A.yaml
scour:
  name: scour_A
  head: 0.0
  spacing: 0.01
  breakwater: {countermeasure: none}
