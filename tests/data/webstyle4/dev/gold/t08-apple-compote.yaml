# Gold for t08-apple-compote.json (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
# A schema.org Recipe as JSON-LD: one step per HowToStep, numbered from 1 in order (NOTES 1).
id: t08-apple-compote
recipe: t08-apple-compote.json
steps:
  - n: 1
    tasks:
      - [cut, "F:りんご"]
      - [trim]                      # core and peel removed: trim; the parts are not coded
  - n: 2
    tasks:
      - [add, "E:鍋", "F:りんご", "A:砂糖", "A:水", "F:レモン汁", "A:シナモンスティック"]   # a juice is F, a dried spice A (section 1)
      - [heat, "C:medium"]
  - n: 3
    tasks:
      - [boil]
      - [skim]
      - [cover, "U:クッキングシート"]   # a sheet that covers is U (section 1); the drop-lid verb is cover
      - [simmer, "C:low", "S:15分"]
  - n: 4
    tasks:
      - [heat_off]
      - [rest]                      # そのまま is no code
  - n: 5
    tasks:
      - [transfer, "U:保存容器|容器"]
      - [rest, "E:冷蔵庫"]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [serve, "F:バニラアイス"]   # an optional clause in a sentence with another action is kept (rule 8)
