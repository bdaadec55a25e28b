# Breakwater scour case D (case C plus a 12 mm rigid impermeable sheet pile below the caisson's landside edge): a caisson on a saturated sand mound, overtopped
# while a head difference h drives seepage through the mound (the scour issue).  The scene is
# built by scoursph.scene.breakwater.scour_scene from the keys below; every other key is a
# default of the scour-case schema (python/scoursph/schemas/scour_case.schema.yaml) and may be set here or with
# --set scour.<key>=...  Run: python -m scoursph run config/scour/D.yaml
scour:
  name: scour_D
  head: 0.05
  spacing: 0.01
  breakwater: {countermeasure: widen_raise_sheetpile}
