// The page's first script, a classic one at the end of <body>: it runs
// when the document has been parsed, before the first layout.
//
// - An embedded panel (?embed=NAME) is marked here, so that the first
//   layout is already the embed's: one panel, no inputs.
// - As a parser-blocking script it also waits for style.css. Chromium
//   lays the page out when parsing ends; without this script that layout
//   ran before the stylesheet had been applied and was thrown away when it
//   came (40 ms of a cold start, measured in headless Chromium).
{
  const embed = new URLSearchParams(location.search).get("embed");
  if (embed) {
    document.body.classList.add("embed");
    const panel = document.getElementById(`panel-${embed.replace(/[^a-z]/g, "")}`) ?? document.getElementById("panel-curves");
    panel.classList.add("embedded");
    // The embed has no status line of its own: errors show above its panel.
    panel.prepend(document.getElementById("status"));
  }
}
