# Gold for n07-oyakodon.json (webstyle13, writer n: email newsletters and voice-assistant readouts; written and
# annotated blind from the spec; CC0-1.0). JSON-LD whose recipeInstructions is ONE ItemList object whose
# itemListElement are HowToSteps (NOTES 2); recipeIngredient strings with the amount in brackets and a leading ◎.
id: n07-oyakodon
recipe: n07-oyakodon.json
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉|鶏もも肉（1/2枚・150g）"]   # 脂 not coded
      - [cut]                         # 2cm角: a size
      - [cut, "F:玉ねぎ|玉ねぎ（1/4個）"]
      - [cut, "F:三つ葉|三つ葉（適量）"]
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵|卵（3個）"]   # 割り入れる (rule 4)
      - [mix, "T:菜箸", "S:軽く"]     # 溶く; 白身を切るように: a simile, no cut
    dropped: [comment]                # ※ a tip
  - n: 3
    tasks:
      - [add, "E:フライパン|小さめのフライパン", "A:だし", "A:醤油", "A:みりん", "A:砂糖"]   # ◎ members
      - [heat, "C:medium"]
      - [boil]                        # 煮立ったら
      - [add, "F:玉ねぎ|玉ねぎ（1/4個）"]
      - [simmer, "S:2分"]
  - n: 4
    tasks:
      - [add, "F:鶏肉|鶏もも肉|鶏もも肉（1/2枚・150g）"]
      - [flip, "S:ときどき|時々"]     # 返しながら (rule 2)
      - [simmer, "S:4分"]
  - n: 5
    tasks:
      - [pour, "F:溶き卵|卵|卵（3個）"]   # 2/3量: a quantity
      - [cover]
      - [simmer, "C:low", "S:30秒"]
  - n: 6
    tasks:
      - [pour, "F:溶き卵|卵|卵（3個）"]   # 残りの: not S
      - [sprinkle, "F:三つ葉|三つ葉（適量）"]
      - [heat_off]
      - [cover]
      - [rest, "S:30秒"]              # 蒸らす
  - n: 7
    tasks:
      - [transfer, "U:どんぶり", "F:ご飯|ご飯（どんぶり2杯分）"]
      - [transfer, "F:@6", "E:フライパン"]   # ? のせる; すべらせるように: a simile; フライパンから: the source pan coded
  - n: 8
    excluded: comment                 # tomorrow's menu; a call for replies
