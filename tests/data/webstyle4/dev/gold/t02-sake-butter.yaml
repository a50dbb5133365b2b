# Gold for t02-sake-butter.txt (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
# Ingredient name and quantity are separated by a tab.
id: t02-sake-butter
recipe: t02-sake-butter.txt
steps:
  - n: 1
    tasks:
      - [sprinkle, "F:鮭|生鮭", "A:塩"]   # a food named as a destination is an F code (rule 5)
      - [rest, "S:10分"]
      # the came-out relative clause has no listed verb (出る)
      - [wipe, "T:キッチンペーパー"]      # what wipe removes (水分) is not coded (rule 6)
      - [sprinkle, "F:薄力粉", "S:薄く"]  # degree of a coating
  - n: 2
    tasks:
      - [trim, "F:しめじ"]
      - [cut]                              # 小房に分ける is cut
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [add, "F:鮭|生鮭"]                 # 皮目から only locates
      - [bake, "S:3分"]
  - n: 4
    tasks:
      - [flip]
      - [add, "F:しめじ"]
      - [cover]
      - [bake, "C:low", "S:4分"]
  - n: 5
    tasks:
      - [add, "A:バター", "A:しょうゆ"]
      - [mix]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [serve, "F:レモン"]
