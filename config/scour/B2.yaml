# Breakwater scour case B2 (h = 7.5 cm, no countermeasure): a caisson on a saturated sand mound, overtopped
# while a head difference h drives seepage through the mound (the scour issue).  The scene is
# built by scoursph.scene.breakwater.scour_scene from the keys below; every other key is a
# default of the scour-case schema (python/scoursph/schemas/scour_case.schema.yaml) and may be set here or with
# --set scour.<key>=...  Run: python -m scoursph run config/scour/B2.yaml
scour:
  name: scour_B2
  head: 0.075
  spacing: 0.01
  breakwater: {countermeasure: none}
