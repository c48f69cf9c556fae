# Standalone tags of the course world (facts/world.md, cfg/apriltags_iaslab.yaml of the course):
# size = the black-border edge in metres (0.8 x the tag box edge). Tags not listed here are ignored.
standalone_tags:
  [
    {id: 1, size: 0.026, name: tag_1},
    {id: 2, size: 0.026, name: tag_2},
    {id: 3, size: 0.026, name: tag_3},
    {id: 4, size: 0.052, name: tag_4},
    {id: 5, size: 0.052, name: tag_5},
    {id: 6, size: 0.052, name: tag_6},
    {id: 7, size: 0.052, name: tag_7},
  ]
