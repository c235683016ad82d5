(function () {
  var form = document.getElementById("filters");
  if (!form) { return; }
  var boxes = form.querySelectorAll("input[name=severity]");
  var rule = document.getElementById("rule");
  function apply() {
    var shown = {};
    for (var i = 0; i < boxes.length; i++) { shown[boxes[i].value] = boxes[i].checked; }
    var code = rule.value;
    var cards = document.querySelectorAll(".finding");
    for (var j = 0; j < cards.length; j++) {
      var card = cards[j];
      card.hidden = !(shown[card.getAttribute("data-severity")] &&
        (code === "" || card.getAttribute("data-rule") === code));
    }
    var groups = document.querySelectorAll(".sev-group");
    for (var k = 0; k < groups.length; k++) {
      groups[k].hidden = groups[k].querySelector(".finding:not([hidden])") === null;
    }
  }
  form.addEventListener("change", apply);
  apply();
})();
