# Mapping of the 12 Aruba activities (CASAS Aruba, as given by the ECAI-2016 benchmark's
# activity.names) onto the thesis' six office contexts. Aruba is one elderly person living
# alone at home, not an office, so every choice below is an analogy; it is a project decision,
# written down here (see README.md in this folder). Load it with hsm::io::LoadLabelMapping:
# every Aruba activity must appear, null excludes it.
format: hsm.label-mapping
version: 1
# Same order as hsm::LabelSet::OfficeContexts().
labels: [concentrating, tired, relaxed, napping, social, neutral]
map:
  # No annotation for this minute (34 % of the data): no ground truth, so it is excluded from
  # training and scoring rather than counted as a context.
  None: null
  # Getting up at night to go to the toilet: awake but drowsy, between sleep and activity.
  Bed_to_Toilet: tired
  # The person lives alone, so a meal is not a social occasion; it is a break from activity,
  # closest to "relaxed" (an office lunch with colleagues would be "social", but Aruba has no
  # colleagues).
  Eating: relaxed
  # Arriving and leaving: passing through, no particular context.
  Enter_Home: neutral
  # Chores: busy, but neither focused mental work nor rest.
  Housekeeping: neutral
  Leave_Home: neutral
  # Chores, as Housekeeping.
  Meal_Preparation: neutral
  # Resting in the living room (sitting, watching TV, reading).
  Relax: relaxed
  # RESPeRATE is a device for guided slow breathing to lower blood pressure, used sitting
  # quietly for about 15 minutes: a relaxation exercise.
  Resperate: relaxed
  # Sleeping is the home counterpart of napping, the office's sleep context.
  Sleeping: napping
  # Chores, as Housekeeping.
  Wash_Dishes: neutral
  # Work at a desk in the office room: the closest activity to the office's focused work.
  Work: concentrating
