# counts (3回) are S; 置く with a duration is rest
rule: "3a.7 S counts"
recipe: |
  ご飯を炊く
  [ingredients]
  米 2合
  水 400ml
  [steps]
  1. 米を3回研ぐ。
  2. 炊飯器に米と水を入れて30分置き、炊く。
expect:
  - n: 1
    tasks:
      - [wash, "F:米", "S:3回"]
  - n: 2
    tasks:
      - [add, "E:炊飯器", "F:米", "A:水"]
      - [rest, "S:30分"]
      - [simmer]
