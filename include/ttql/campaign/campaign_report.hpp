// A campaign's page (docs/campaign.md, "Report"): the per-cell table, the distribution of
// Proposition 1's tightness per differing component, and links to the extreme pairs.
#pragma once
#include <filesystem>
#include <string>

namespace ttql {

// Marks a page as this command's (write_output_file replaces only such a page, unchanged since).
inline constexpr const char* kCampaignReportMark = "<meta name=\"ttql-campaign-report\" content=\"";

// Runs `checker campaign DIR` first and throws UsageError (with the checker's lines) unless it
// verifies and campaign.json and campaign-summary.json hold the same bytes before and after;
// then renders the page from those bytes and the tasks' summary.json files. Links are relative
// to `page_dir`, where the page will be. The numbers shown are the summary's exact rationals
// rounded outward to 4 digits; the histogram (SVG) plots each pair's upper end.
std::string campaign_report_html(const std::filesystem::path& dir, const std::filesystem::path& checker,
                                 const std::filesystem::path& page_dir);

}  // namespace ttql
