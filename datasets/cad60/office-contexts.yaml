# CAD-60 activity -> office context (project decision, see README.md here). CAD-60 (Sung et
# al., ICRA 2012) is not bundled: the names below are its 14 activities in snake_case, as they
# are to be written in the labels CSV (`file,person,activity`).
format: hsm.label-mapping
version: 1
labels: [concentrating, tired, relaxed, napping, social, neutral]
map:
  talking_on_the_phone: social
  talking_on_couch: social
  writing_on_whiteboard: concentrating
  working_on_computer: concentrating
  drinking_water: relaxed
  relaxing_on_couch: relaxed
  still: neutral
  # Personal care, kitchen and "random": no office meaning.
  rinsing_mouth_with_water: null
  brushing_teeth: null
  wearing_contact_lenses: null
  cooking_chopping: null
  cooking_stirring: null
  opening_pill_container: null
  random: null
