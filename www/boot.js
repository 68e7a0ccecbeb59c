// The page's first script, a classic one at the end of <body>: it runs
// when the document has been parsed, as a rule before app.js (a module,
// loaded async, whose imports take longer to come in).
//
// - It starts compiling the module, unless app.js ran first and loads
//   it itself. app.js instantiates what it gets here; on any failure (a
//   server sending the module with another MIME type, say) it loads the
//   module the usual way.
// - An embedded panel (?embed=NAME) is marked here, before app.js has
//   built the page: the page is built as the embed's, one panel, no
//   inputs.
// - As a parser-blocking script it also waits for style.css. Chromium
//   lays the page out when parsing ends; without this script that layout
//   ran before the stylesheet had been applied and was thrown away when it
//   came.
{
  if (!("railcontactModule" in window)) {
    window.railcontactModule = typeof WebAssembly === "object" && typeof WebAssembly.compileStreaming === "function"
      ? WebAssembly.compileStreaming(fetch("pkg/railcontact_bg.wasm")).catch(() => undefined)
      : undefined;
  }
  const embed = new URLSearchParams(location.search).get("embed");
  if (embed) {
    document.body.classList.add("embed");
    const panel = document.getElementById(`panel-${embed.replace(/[^a-z]/g, "")}`) ?? document.getElementById("panel-curves");
    panel.classList.add("embedded");
    // The embed has no status line of its own: errors show above its panel.
    panel.prepend(document.getElementById("status"));
  }
}
